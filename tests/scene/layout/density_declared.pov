// #layout density with a declared float function (of fewer parameters than
// three: it gets x), with a declared pigment, and avoid with an object
// statement written in place: the same statistics as the literal forms.
// - density F, F(x) = x, inside a unit box: x marginal 2x (chi-square);
// - density P, P a declared pigment of grey x (a gradient x ramp): x marginal 2x;
// - avoid sphere { ... } written in place: no point inside it.
// expect-debug: declared function x n=8000 df=9 chi2=\S+ limit=\S+ PASS$
// expect-debug: declared pigment x n=8000 df=9 chi2=\S+ limit=\S+ PASS$
// expect-debug: avoid object statement PASS$
#version 3.7;
#include "layout_check.inc"

#declare F = function(A) { A }
#declare Bins = 10;
#declare X = array[Bins];
#declare Share = array[Bins];
#for (I, 0, Bins - 1) #declare X[I] = 0; #declare Share[I] = pow((I + 1)/Bins, 2) - pow(I/Bins, 2); #end
#macro Count(P) #declare X[min(Bins - 1, floor(P.x*Bins))] = X[min(Bins - 1, floor(P.x*Bins))] + 1; #end
#layout { inside box { 0, 1 } density F count 8000 seed 11 macro Count }
Check_Chi2("declared function x", X, Share)

#declare Ramp = pigment { gradient x colour_map { [0 rgb 0] [1 rgb 1] } }   // grey x on [0, 1)
#for (I, 0, Bins - 1) #declare X[I] = 0; #end
#layout { inside box { 0, 1 } density Ramp count 8000 seed 12 macro Count }
Check_Chi2("declared pigment x", X, Share)

#declare Bad = 0;
#macro Outside(P) #if (vlength(P - <0.5, 0.5, 0.5>) <= 0.4) #declare Bad = Bad + 1; #end #end
#layout { inside box { 0, 1 } avoid sphere { <0.5, 0.5, 0.5>, 0.4 } count 3000 seed 13 macro Outside }
Check("avoid object statement", (Bad = 0))
