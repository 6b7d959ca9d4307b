// #layout error: a macro with 6 parameters. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: macro 'Six' has 6 parameters; a layout macro takes at most 5 \(Point, Normal, Colour, Index, Accept\)
// expect-error-line: 9
#version 3.7;
#macro Six(P, N, C, I, A, Extra) #end
#layout { inside sphere { 0, 1 } count 5
  macro Six
}
