// #layout error (section 4): jitter above 1. A parse error naming #layout, at the line written.
// expect-error: #layout: jitter must lie in \[0, 1\] \(it is 1.5\)
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } grid 0.5
  jitter 1.5
  macro M }
