// #layout error (section 4): direction twice. A parse error naming #layout, at the line written.
// expect-error: #layout: 'direction' given twice
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { on_top box { 0, 1 } count 5 direction x
  direction z
  macro M }
