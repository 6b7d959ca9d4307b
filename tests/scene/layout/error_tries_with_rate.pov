// #layout error (section 4): tries with rate. A parse error naming #layout, at the line written.
// expect-error: #layout: 'tries' does not apply with 'rate'
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } rate 2
  tries 10
  macro M }
