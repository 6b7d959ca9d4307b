// Time per point of #layout with min_distance, from 10 000 to 1 000 000
// points: inside a box whose volume grows with N, so that the density of
// points (and so the chance of a candidate being too close) is the same at
// every N; the macro is tiny, so the time is the layout's and the macro
// call's. Declare=N=...
#version 3.7;
#ifndef (N) #declare N = 100000; #end
#declare D = 1;
// 8 unit volumes per point: a sixth of the random-packing density at D = 1.
#declare L = pow(8*N, 1/3);
#macro Mark() #end
#layout { inside box { 0, L } count N min_distance D seed 1 macro Mark }
