// #layout error (section 4): avoid with something that is neither an array nor an object. A parse error naming #layout, at the line written.
// expect-error: #layout: 'avoid' needs an array of points \(then 'distance D'\) or an object, not '3'
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } count 5
  avoid 3
  macro M }
