// Benchmark loop: 1 000 000 calls of makevalue() with a 10 000-ordinate density (see run.sh).
#version 3.7;
global_settings { assumed_gamma 1 }
#include "setup.inc"
#for (I, 1, Calls)
  #declare Sum = Sum + makevalue(large_density, 0.0, 1.0, random_stream);
#end
#debug concat("loop_makevalue10k: mean of ", str(Calls, 0, 0), " values = ", str(Sum / Calls, 0, 6), "\n")
