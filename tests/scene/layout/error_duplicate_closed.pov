// #layout error (section 4): closed twice. A parse error naming #layout, at the line written.
// expect-error: #layout: 'closed' given twice
// expect-error-line: 8
#version 3.7;
#macro M() #end
#declare S = spline { linear_spline 0, <0, 0, 0> 1, <1, 0, 0> }
#layout { along S count 3 closed
  closed
  macro M }
