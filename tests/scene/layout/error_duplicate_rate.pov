// #layout error (section 4): rate twice. A parse error naming #layout, at the line written.
// expect-error: #layout: 'rate' given twice
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } rate 2
  rate 3
  macro M }
