// #layout error (section 4): avoid POINTS with a negative distance. A parse error naming #layout, at the line written.
// expect-error: #layout: the avoid distance must be a finite number >= 0 \(it is -1\)
// expect-error-line: 8
#version 3.7;
#macro M() #end
#declare A = array[1] { <0, 0, 0> }
#layout { inside box { 0, 1 } count 5
  avoid A distance -1
  macro M }
