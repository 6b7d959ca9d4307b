// #layout density pigment { image_map { png ... } }: a PNG of two pixels,
// white and black, mapped onto the top of a unit box (image_map covers
// <0,0>..<1,1> of the xy plane; rotated into xz). Points land only on the
// white half (density 1), none on the black half (density 0), and on the
// white half uniformly (its two quarters share alike).
// expect-debug: #layout at line 19: on_top placed 4000 of 4000 points
// expect-debug: none on the black half PASS$
// expect-debug: white quarters k=\d+ n=4000 .* PASS$
#version 3.7;
#include "layout_check.inc"

#declare Halves = pigment { image_map { png "density_halves.png" } rotate 90*x }
#declare Black = 0;
#declare Quarter = 0;
#macro Count(P)
  #if (P.x >= 0.5) #declare Black = Black + 1; #end
  #if (P.x < 0.25) #declare Quarter = Quarter + 1; #end
#end
#layout {
  on_top box { 0, 1 } density pigment { Halves } count 4000 seed 14 macro Count }
Check("none on the black half", (Black = 0))
Check_Share("white quarters", Quarter, 4000, 0.5)
