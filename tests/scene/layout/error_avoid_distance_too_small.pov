// #layout error (section 4): avoid POINTS with a distance above 0 but too small to be told from 0.
// expect-exit: nonzero
// expect-error: #layout: the avoid distance 1e-200 is too small to be told from 0 \(the least is 1e-150\); write 0 for none\.
// expect-error-line: 9
#version 3.7;
#macro M() #end
#declare A = array[1] { <0, 0, 0> }
#layout { inside box { 0, 1 } count 5
  avoid A distance 1e-200
  macro M }
