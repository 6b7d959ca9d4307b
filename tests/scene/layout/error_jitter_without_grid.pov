// #layout error (section 4): jitter without grid. A parse error naming #layout, at the line written.
// expect-error: #layout: 'jitter' needs 'grid SPACING'
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } count 5
  jitter 0.5
  macro M }
