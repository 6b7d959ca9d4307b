// #layout on_surface uniform with density function { (1 + y) / 2 } on the
// unit sphere: y is uniform on the sphere (Archimedes), so the accepted
// points' y has density (1 + y) / 2 on [-1, 1]: bin [a, b] has share
// ((1 + b)^2 - (1 + a)^2) / 4.
// expect-debug: #layout at line 23: on_surface uniform placed 10000 of 10000 points
// expect-debug: density y n=10000 df=9 chi2=\S+ limit=\S+ PASS$
#version 3.7;
#include "layout_check.inc"

#declare Bins = 10;
#declare Y = array[Bins];
#declare Share = array[Bins];
#for (I, 0, Bins - 1)
  #declare Y[I] = 0;
  #local A = -1 + 2*I/Bins;
  #local B = -1 + 2*(I + 1)/Bins;
  #declare Share[I] = (pow(1 + B, 2) - pow(1 + A, 2))/4;
#end
#macro Count(P)
  #local I = min(Bins - 1, floor((P.y + 1)/2*Bins));
  #declare Y[I] = Y[I] + 1;
#end
#layout { on_surface sphere { 0, 1 } uniform density function { (1 + y)/2 } count 10000 seed 5 macro Count }
Check_Chi2("density y", Y, Share)
