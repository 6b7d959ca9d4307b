// #layout error: tries < 1. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: tries must be an integer of at least 1 \(it is 0\)
// expect-error-line: 9
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 5
  tries 0
  macro M }
