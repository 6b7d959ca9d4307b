// The surface is the boundary of the solid, as merge has it: on a union of
// two overlapping spheres no point lies on the hidden seam (the part of one
// sphere inside the other), whichever surface method; all of them still
// reach the count, and uniform gives the visible shells (3 pi each, 4 pi
// less a cap of height 1/2) equal shares.
// expect-exit: 0
// expect-debug: seam uniform none inside PASS$
// expect-debug: seam uniform share k=\d+ n=4000 .* PASS$
// expect-debug: seam chord none inside PASS$
// expect-debug: seam probe none inside PASS$
#version 3.7;
#include "layout_check.inc"

#declare A = <0, 0, 0>;
#declare B = <1, 0, 0>;
#declare Pair = union { sphere { A, 1 } sphere { B, 1 } }
#macro Tally(P)
  #declare Seen = Seen + 1;
  #if (vlength(P - A) < 1 - 1e-6 | vlength(P - B) < 1 - 1e-6) #declare Bad = Bad + 1; #end
  #if (abs(vlength(P - A) - 1) < 1e-6) #declare OnA = OnA + 1; #end
#end
#macro Report(Name)
  #debug concat(Name, " points=", str(Seen, 0, 0), " on the seam=", str(Bad, 0, 0), "\n")
  Check(concat(Name, " none inside"), ((Bad = 0) & (Seen = 4000)))
#end
#declare Seen = 0; #declare Bad = 0; #declare OnA = 0;
#layout { on_surface Pair uniform count 4000 seed 1 macro Tally }
Report("seam uniform")
Check_Share("seam uniform share", OnA, 4000, 0.5)
#declare Seen = 0; #declare Bad = 0;
#layout { on_surface Pair chord count 4000 seed 2 macro Tally }
Report("seam chord")
#declare Seen = 0; #declare Bad = 0;
#layout { on_surface Pair probe count 4000 seed 3 macro Tally }
Report("seam probe")
