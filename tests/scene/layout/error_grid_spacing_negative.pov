// #layout error (section 4): a negative grid spacing. A parse error naming #layout, at the line written.
// expect-error: #layout: the grid spacing must be positive on every axis \(it is <-0.5, -0.5, -0.5>\)
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { on_top box { 0, 1 }
  grid -0.5
  macro M }
