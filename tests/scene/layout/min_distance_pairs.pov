// #layout min_distance D: every two accepted points are at least D apart,
// checked by brute force over all pairs of the `into` array; and the
// layout still reaches its count. Inside a box and on a sphere's surface.
// expect-exit: 0
// expect-debug: inside pairs n=600 closest/D=\S+ PASS$
// expect-debug: surface pairs n=400 closest/D=\S+ PASS$
#version 3.7;
#include "layout_check.inc"

#macro Closest(A)
  #local M = 1e30;
  #local Count = dimension_size(A, 1);
  #for (I, 1, Count - 1)
    #for (J, 0, I - 1)
      #local M = min(M, vlength(A[I] - A[J]));
    #end
  #end
  M
#end
#macro Report(Name, A, Want, D)
  #local Count = dimension_size(A, 1);
  #local M = Closest(A);
  #local Ok = false; #if ((Count = Want) & (M >= D)) #local Ok = true; #end
  #debug concat(Name, " n=", str(Count, 0, 0), " closest/D=", str(M/D, 0, 4), Verdict(Ok), "\n")
#end
#macro Nothing() #end

#declare D = 0.08;
#layout { inside box { 0, 1 } count 600 min_distance D seed 4 into Inner macro Nothing }
Report("inside pairs", Inner, 600, D)

#declare D = 0.1;
#layout { on_surface sphere { 0, 1 } chord count 400 min_distance D seed 4 into Outer macro Nothing }
Report("surface pairs", Outer, 400, D)
