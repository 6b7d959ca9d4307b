// #layout error: stream with a number that is no stream. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: 'stream' needs a random stream made with seed\(\)
// expect-error-line: 9
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 5
  stream 1000
  macro M }
