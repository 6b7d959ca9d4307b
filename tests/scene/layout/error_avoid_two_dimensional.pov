// #layout error (section 4): avoid with a 2-D array. A parse error naming #layout, at the line written.
// expect-error: #layout: 'avoid' needs a one-dimensional array of vectors; this one has 2 dimensions
// expect-error-line: 8
#version 3.7;
#macro M() #end
#declare A = array[2][2] { { <0, 0, 0>, <1, 0, 0> }, { <0, 1, 0>, <1, 1, 0> } }
#layout { inside box { 0, 1 } count 5
  avoid A distance 1
  macro M }
