// #layout error (section 4): count after rate. A parse error naming #layout, at the line written.
// expect-error: #layout: 'count' and 'rate' exclude each other
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } rate 3
  count 5
  macro M }
