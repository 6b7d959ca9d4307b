// #layout error (section 4): rate after tries. A parse error naming #layout, at the line written.
// expect-error: #layout: 'tries' does not apply with 'rate'
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } tries 10
  rate 2
  macro M }
