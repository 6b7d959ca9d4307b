// #layout error (section 4): rate with grid. A parse error naming #layout, at the line written.
// expect-error: #layout: 'rate' does not go with 'grid'
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } grid 0.5
  rate 2
  macro M }
