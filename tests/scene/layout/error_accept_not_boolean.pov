// #layout error: the macro leaves Accept holding something that is not true or false. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: the macro's Accept parameter 'Keep' must hold true or false when the macro ends
// expect-error-line: 10
#version 3.7;
#macro M(P, N, C, I, Keep)
  #declare Keep = "no";
#end
#layout { inside sphere { 0, 1 } count 5 macro M }
