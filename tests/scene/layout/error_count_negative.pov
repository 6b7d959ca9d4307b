// #layout error: a negative count. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: count must be a non-negative integer \(it is -3\)
// expect-error-line: 9
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 }
  count -3
  macro M }
