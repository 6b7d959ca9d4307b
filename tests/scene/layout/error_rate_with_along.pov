// #layout error (section 4): rate with along. A parse error naming #layout, at the line written.
// expect-error: #layout: 'rate' does not go with 'along'
// expect-error-line: 8
#version 3.7;
#macro M() #end
#declare S = spline { linear_spline 0, <0, 0, 0> 1, <1, 0, 0> }
#layout { along S
  rate 2
  macro M }
