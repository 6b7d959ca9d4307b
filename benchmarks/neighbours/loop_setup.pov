// Benchmark: the set-up alone (see run.sh).
#version 3.7;
global_settings { assumed_gamma 1 }
#include "setup.inc"
#debug concat("loop_setup: ", str(N, 0, 0), " points\n")
