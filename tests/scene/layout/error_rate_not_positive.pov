// #layout error (section 4): rate of zero. A parse error naming #layout, at the line written.
// expect-error: #layout: rate must be a positive number \(it is 0\)
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 }
  rate 0
  macro M }
