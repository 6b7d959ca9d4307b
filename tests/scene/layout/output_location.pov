// What the macro emits goes where #layout stands: into the scene at top
// level (the scene's only objects are the 7 spheres of a top-level layout,
// so povray does not warn "No objects in scene"), into a union written
// around it, into a #declare'd union (its members are at the points and
// its bounds are theirs). A tolerance of 1e-5 allows for single-precision
// bounding boxes.
// expect-exit: 0
// expect-debug: output union holds the points PASS$
// expect-debug: output declared union holds the points PASS$
// expect-debug: output declared union bounds PASS$
// expect-no-warning: No objects in scene
#version 3.7;
#include "layout_check.inc"
global_settings { assumed_gamma 1 }

#macro Dot(P) sphere { P, 0.05 } #end
#layout { inside box { <-10, -10, 10>, <-9, -9, 11> } count 7 seed 1 macro Dot }

#declare U = union {
  #layout { inside box { 0, 1 } count 5 seed 2 into InU macro Dot }
}
#declare Ok = true;
#for (I, 0, 4)
  #if (!inside(U, InU[I]) | !inside(U, InU[I] + 0.04*x) | inside(U, InU[I] + 0.06*x)) #declare Ok = false; #end
#end
Check("output union holds the points", (Ok))

#declare G = union {
  sphere { <100, 100, 100>, 0.05 }
  #layout { inside box { -3, -2 } count 5 seed 3 into InG macro Dot }
}
#declare Ok = true;
#for (I, 0, 4)
  #if (!inside(G, InG[I])) #declare Ok = false; #end
#end
Check("output declared union holds the points", (Ok))
#declare Lo = InG[0];
#for (I, 1, 4) #declare Lo = <min(Lo.x, InG[I].x), min(Lo.y, InG[I].y), min(Lo.z, InG[I].z)>; #end
#declare Ok = false;
#if (vlength(min_extent(G) - (Lo - 0.05)) < 1e-5 & vlength(max_extent(G) - 100.05) < 1e-4) #declare Ok = true; #end
Check("output declared union bounds", (Ok))
