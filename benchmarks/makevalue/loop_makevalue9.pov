// Benchmark loop: 1 000 000 calls of makevalue() with the 9-ordinate gaussian (see run.sh).
#version 3.7;
global_settings { assumed_gamma 1 }
#include "setup.inc"
#for (I, 1, Calls)
  #declare Sum = Sum + makevalue(gaussian_density, 170.0, 30.0, random_stream);
#end
#debug concat("loop_makevalue9: mean of ", str(Calls, 0, 0), " values = ", str(Sum / Calls, 0, 6), "\n")
