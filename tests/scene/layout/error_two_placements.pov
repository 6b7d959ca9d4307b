// #layout error: a second placement. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: only one placement per layout
// expect-error-line: 9
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 5
  on_top box { 0, 1 }
  macro M }
