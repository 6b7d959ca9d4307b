// #layout error (section 4): density of something that is neither a float function nor a pigment. A parse error naming #layout, at the line written.
// expect-error: #layout: 'density' needs a float function .* or a pigment .*, not '3'
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } count 5
  density 3
  macro M }
