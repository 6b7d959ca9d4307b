// #layout error (section 4): grid after rate. A parse error naming #layout, at the line written.
// expect-error: #layout: 'rate' does not go with 'grid'
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } rate 2
  grid 0.5
  macro M }
