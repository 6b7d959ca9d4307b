// #layout density function { x } inside a unit box: candidates are kept with
// probability x, so the accepted points' x marginal has density 2x on [0, 1]
// (bin [a, b] has share b^2 - a^2), y and z stay uniform.
// expect-debug: #layout at line 24: inside placed 12000 of 12000 points
// expect-debug: density x n=12000 df=9 chi2=\S+ limit=\S+ PASS$
// expect-debug: density z n=12000 df=9 chi2=\S+ limit=\S+ PASS$
#version 3.7;
#include "layout_check.inc"

#declare Bins = 10;
#declare X = array[Bins];
#declare Z = array[Bins];
#declare ShareX = array[Bins];
#declare ShareZ = array[Bins];
#for (I, 0, Bins - 1)
  #declare X[I] = 0; #declare Z[I] = 0;
  #declare ShareX[I] = pow((I + 1)/Bins, 2) - pow(I/Bins, 2);
  #declare ShareZ[I] = 1/Bins;
#end
#macro Count(P)
  #declare X[min(Bins - 1, floor(P.x*Bins))] = X[min(Bins - 1, floor(P.x*Bins))] + 1;
  #declare Z[min(Bins - 1, floor(P.z*Bins))] = Z[min(Bins - 1, floor(P.z*Bins))] + 1;
#end
#layout { inside box { 0, 1 } density function { x } count 12000 seed 3 macro Count }
Check_Chi2("density x", X, ShareX)
Check_Chi2("density z", Z, ShareZ)
