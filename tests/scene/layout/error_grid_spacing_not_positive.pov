// #layout error (section 4): a grid spacing of zero on one axis. A parse error naming #layout, at the line written.
// expect-error: #layout: the grid spacing must be positive on every axis \(it is <1, 0, 1>\)
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 }
  grid <1, 0, 1>
  macro M }
