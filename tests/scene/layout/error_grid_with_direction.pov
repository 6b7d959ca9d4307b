// #layout error (section 4): an on_top grid with a direction other than -y. A parse error naming #layout, at the line written.
// expect-error: #layout: an on_top grid casts its rays straight down; 'direction' other than -y does not go with 'grid'
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { on_top box { 0, 1 } direction x
  grid 0.5
  macro M }
