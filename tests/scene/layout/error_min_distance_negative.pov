// #layout error: a negative min_distance. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: min_distance must not be negative \(it is -0\.1\)
// expect-error-line: 9
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 5
  min_distance -0.1
  macro M }
