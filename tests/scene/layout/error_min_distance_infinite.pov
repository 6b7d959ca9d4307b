// #layout error: min_distance 1e400 reads as infinity; one "#layout:" prefix.
// expect-exit: nonzero
// expect-error: Parse Error: #layout: min_distance must be a finite number \(it is inf\)\.
// expect-no-warning: layout: layout:
// expect-error-line: 8
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 3 min_distance 1e400 macro M }
