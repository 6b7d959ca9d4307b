// #layout error (section 4): direction with inside. A parse error naming #layout, at the line written.
// expect-error: #layout: 'direction' needs on_top
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } count 5
  direction x
  macro M }
