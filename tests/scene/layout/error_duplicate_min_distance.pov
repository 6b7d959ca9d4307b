// #layout error: 'min_distance' given twice. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: 'min_distance' given twice
// expect-error-line: 10
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 5 macro M
  min_distance 0.1
  min_distance 0.1 }
