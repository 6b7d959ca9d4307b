// #layout error: a min_distance above 0 but too small to be told from 0 (its
// square underflows) is refused, with the least allowed.
// expect-exit: nonzero
// expect-error: Parse Error: #layout: min_distance 1e-200 is too small to be told from 0 \(the least is 1e-150\); write 0 for none\.
// expect-error-line: 9
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 3
  min_distance 1e-200 macro M }
