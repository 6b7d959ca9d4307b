// Benchmark loop: 1 000 000 calls of rand() (see run.sh).
#version 3.7;
global_settings { assumed_gamma 1 }
#include "setup.inc"
#for (I, 1, Calls)
  #declare Sum = Sum + rand(random_stream);
#end
#debug concat("loop_rand: mean of ", str(Calls, 0, 0), " values = ", str(Sum / Calls, 0, 6), "\n")
