// #layout error: 'into' cannot hold more points than a POV-Ray array.
// expect-exit: nonzero
// expect-error: error_count_into_too_large\.pov' line 6: Parse Error: #layout: count 3000000000 is more than the 2147483647 points an 'into' array can hold\.
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 3e9 into Points macro M }
