// #layout error (section 4): grid twice. A parse error naming #layout, at the line written.
// expect-error: #layout: 'grid' given twice
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } grid 0.5
  grid 0.25
  macro M }
