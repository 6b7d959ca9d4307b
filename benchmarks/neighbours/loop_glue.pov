// Benchmark loop: the nearest loop's parsing and glue without its index
// work: 1 000 000 calls of nearest(Q, P[I], 2) on a 2-point array (see run.sh).
#version 3.7;
global_settings { assumed_gamma 1 }
#include "setup.inc"
#declare Q = array[2] { <0, 0, 0>, <100, 100, 100> }
#for (I, 0, Calls - 1)
  #declare Sum = Sum + nearest(Q, P[I], 2);
#end
#debug concat("loop_glue: mean of ", str(Calls, 0, 0), " values = ", str(Sum / Calls, 0, 6), "\n")
