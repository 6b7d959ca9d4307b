// #layout on_top OBJECT direction V: rays along V; the points are uniform
// over the area seen from -V. A wall seen along +x: every point on its
// face x = 0, Normal -x, uniform over y and z (chi-square on 8 x 4 cells),
// and every ray hits (the frame is the wall's shadow).
// expect-debug: #layout at line 20: on_top placed 6400 of 6400 points in 6400 tries
// expect-debug: wall cells n=6400 df=31 chi2=\S+ limit=\S+ PASS$
// expect-debug: on the face, normal -x PASS$
#version 3.7;
#include "layout_check.inc"

#declare Cells = array[32];
#declare Uniform = array[32];
#for (I, 0, 31) #declare Cells[I] = 0; #declare Uniform[I] = 1/32; #end
#declare Face = true;
#macro Ivy(P, Normal)
  #if (abs(P.x) > 1e-9 | vlength(Normal + x) > 1e-9) #declare Face = false; #end
  #local I = min(7, floor(P.y/2*8))*4 + min(3, floor(P.z*4));
  #declare Cells[I] = Cells[I] + 1;
#end
#layout { on_top box { 0, <0.2, 2, 1> } direction x count 6400 seed 10 macro Ivy }
Check_Chi2("wall cells", Cells, Uniform)
Check("on the face, normal -x", Face)
