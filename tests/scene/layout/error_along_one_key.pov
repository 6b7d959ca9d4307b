// #layout error (section 4): along a spline of one key. A parse error naming #layout, at the line written.
// expect-error: #layout: the spline after 'along' has 1 key; a row needs at least two
// expect-error-line: 8
#version 3.7;
#macro M() #end
#declare S = spline { linear_spline 0, <0, 0, 0> }
#layout {
  along S count 3
  macro M }
