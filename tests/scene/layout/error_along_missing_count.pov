// #layout error (section 4): along without count. A parse error naming #layout, at the line written.
// expect-error: #layout: 'count N' is missing; 'along' places N points along the spline
// expect-error-line: 8
#version 3.7;
#macro M() #end
#declare S = spline { linear_spline 0, <0, 0, 0> 1, <1, 0, 0> }
#layout { along S
  macro M }
