// #layout error: seed and stream both given. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: give 'seed' or 'stream' once
// expect-error-line: 10
#version 3.7;
#macro M(P) #end
#declare R = seed(3);
#layout { inside sphere { 0, 1 } count 5 seed 2
  stream R
  macro M }
