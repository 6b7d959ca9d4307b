// #layout error (section 4): along after another placement. A parse error naming #layout, at the line written.
// expect-error: #layout: 'along SPLINE' is a placement: it must come first
// expect-error-line: 8
#version 3.7;
#macro M() #end
#declare S = spline { linear_spline 0, <0, 0, 0> 1, <1, 0, 0> }
#layout { inside box { 0, 1 } count 3
  along S
  macro M }
