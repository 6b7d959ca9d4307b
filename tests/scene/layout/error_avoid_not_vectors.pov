// #layout error (section 4): avoid with an array of floats. A parse error naming #layout, at the line written.
// expect-error: #layout: 'avoid' needs an array of vectors \(3-D points\); element 0 is not a vector
// expect-error-line: 8
#version 3.7;
#macro M() #end
#declare A = array[2] { 1, 2 }
#layout { inside box { 0, 1 } count 5
  avoid A distance 1
  macro M }
