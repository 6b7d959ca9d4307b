// #layout error: a min_distance layout indexes at most 2^32 - 2 points.
// expect-exit: nonzero
// expect-error: error_count_min_distance_too_large\.pov' line 6: Parse Error: #layout: count 10000000000 is more than the 4294967294 points a layout with min_distance can hold\.
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 1e10 min_distance 1 macro M }
