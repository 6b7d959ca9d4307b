// #layout error (section 4): rate with on_surface probe. A parse error naming #layout, at the line written.
// expect-error: #layout: 'rate' needs on_surface uniform: 'on_surface probe' is not uniform
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { on_surface sphere { 0, 1 } probe
  rate 2
  macro M }
