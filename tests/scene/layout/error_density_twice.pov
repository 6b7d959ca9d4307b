// #layout error (section 4): 'density' given twice. A parse error naming #layout, at the line written.
// expect-error: #layout: 'density' given twice\.
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } count 5 density function { x }
  density function { y }
  macro M }
