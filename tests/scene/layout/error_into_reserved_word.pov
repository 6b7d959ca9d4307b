// #layout error: into with a reserved word. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: 'into' needs an identifier for the array of points, not the reserved word 'sphere'
// expect-error-line: 9
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 5
  into sphere
  macro M }
