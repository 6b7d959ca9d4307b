// #layout error (section 4): grid with on_surface. A parse error naming #layout, at the line written.
// expect-error: #layout: 'grid' needs inside or on_top .*, not on_surface uniform
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { on_surface sphere { 0, 1 } count 5
  grid 0.5
  macro M }
