// #layout error (section 4): a zero direction. A parse error naming #layout, at the line written.
// expect-error: #layout: the on_top direction must be a non-zero vector
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { on_top box { 0, 1 } count 5
  direction <0, 0, 0>
  macro M }
