// Benchmark loop: 1 000 000 calls of nearest(P, P[I], 2) (see run.sh).
#version 3.7;
global_settings { assumed_gamma 1 }
#include "setup.inc"
#for (I, 0, Calls - 1)
  #declare Sum = Sum + nearest(P, P[I], 2);
#end
#debug concat("loop_nearest: mean of ", str(Calls, 0, 0), " values = ", str(Sum / Calls, 0, 6), "\n")
