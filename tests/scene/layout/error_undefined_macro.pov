// #layout error: an undefined macro. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: 'Nowhere' is not a declared macro
// expect-error-line: 8
#version 3.7;
#layout { inside sphere { 0, 1 } count 5
  macro Nowhere
}
