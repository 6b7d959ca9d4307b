// #layout error: no count. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: 'count N' is missing
// expect-error-line: 10
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 }
  macro M
}
