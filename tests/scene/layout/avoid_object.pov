// #layout avoid OBJECT: no accepted point is inside the avoided object
// (POV-Ray's inside test); avoid may be given several times (a pond and a
// path), and all apply. The share of tries left is the box's volume
// outside both: 1 - (pond + path) / box.
// expect-debug: #layout at line 16: inside placed 4000 of 4000 points
// expect-debug: none inside PASS$
#version 3.7;
#include "layout_check.inc"

#declare Pond = sphere { <0.5, 0.5, 0.5>, 0.3 }
#declare Path = box { <0, 0, 0.9>, <1, 1, 1> }
#declare Bad = 0;
#macro Count(P)
  #if (inside(Pond, P) | inside(Path, P)) #declare Bad = Bad + 1; #end
#end
#layout {
  inside box { 0, 1 }
  avoid Pond avoid Path count 4000 seed 6 macro Count }
Check("none inside", (Bad = 0))
