// #layout error: a surface method not right after the object. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: 'chord' must follow 'on_surface OBJECT' directly
// expect-error-line: 9
#version 3.7;
#macro M(P) #end
#layout { on_surface sphere { 0, 1 } count 5
  chord
  macro M }
