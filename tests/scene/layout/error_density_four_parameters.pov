// #layout error (section 4): a density function of more than three parameters. A parse error naming #layout, at the line written.
// expect-error: #layout: the density function takes 4 parameters; it gets the point's x, y, z, so it may declare at most 3
// expect-error-line: 8
#version 3.7;
#macro M() #end
#declare F = function(A, B, C, D) { A + D }
#layout { inside box { 0, 1 } count 5
  density F
  macro M }
