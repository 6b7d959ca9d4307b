// #layout error: no macro. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: 'macro MACRO_NAME' is missing
// expect-error-line: 9
#version 3.7;
#layout { inside sphere { 0, 1 }
  count 5
}
