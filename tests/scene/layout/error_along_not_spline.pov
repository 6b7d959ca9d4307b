// #layout error (section 4): along with an object instead of a spline. A parse error naming #layout, at the line written.
// expect-error: #layout: 'along' needs a spline identifier .*, not 'Ball'
// expect-error-line: 8
#version 3.7;
#macro M() #end
#declare Ball = sphere { 0, 1 }
#layout { along
  Ball count 3
  macro M }
