// #layout on_surface, each method, on a CSG body (the peer monster's):
// every point is on the boundary of the solid — just behind it along the
// normal is inside the body, just in front of it is outside — so the
// normal points out of the solid.
// expect-exit: 0
// expect-debug: uniform boundary PASS$
// expect-debug: chord boundary PASS$
// expect-debug: probe boundary PASS$
#version 3.7;
#include "layout_check.inc"

#declare Body = union {
  sphere { <0, 0, 0>, 1 }
  sphere { <0, 1.2, 0>, 0.6 }
  cylinder { <-1.3, 0.3, 0>, <1.3, 0.3, 0>, 0.25 }
  difference { torus { 0.8, 0.2 rotate 90*x translate <0, -0.8, 0> } box { <-2, -0.4, -2>, <2, 2, 2> } }
}
#declare E = 1e-5;
#macro Tally(P, Nrm)
  #if (!inside(Body, P - E*Nrm) | inside(Body, P + E*Nrm))
    #declare Bad = Bad + 1;
  #end
  #declare Seen = Seen + 1;
#end
#macro Report(Name)
  #debug concat(Name, " points=", str(Seen, 0, 0), " off the boundary=", str(Bad, 0, 0), "\n")
  Check(concat(Name, " boundary"), ((Bad = 0) & (Seen = 3000)))
#end

#declare Bad = 0; #declare Seen = 0;
#layout { on_surface Body uniform count 3000 seed 1 macro Tally }
Report("uniform")
#declare Bad = 0; #declare Seen = 0;
#layout { on_surface Body chord count 3000 seed 2 macro Tally }
Report("chord")
#declare Bad = 0; #declare Seen = 0;
#layout { on_surface Body probe count 3000 seed 3 macro Tally }
Report("probe")
