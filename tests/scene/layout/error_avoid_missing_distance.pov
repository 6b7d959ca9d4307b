// #layout error (section 4): avoid POINTS without distance. A parse error naming #layout, at the line written.
// expect-error: #layout: 'avoid POINTS' needs 'distance D' after the array
// expect-error-line: 8
#version 3.7;
#macro M() #end
#declare A = array[1] { <0, 0, 0> }
#layout { inside box { 0, 1 } count 5
  avoid A
  macro M }
