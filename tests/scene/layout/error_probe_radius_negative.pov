// #layout error: a probe radius that is not positive. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: the probe RADIUS must be positive \(it is -0\.5\)
// expect-error-line: 8
#version 3.7;
#macro M(P) #end
#layout { on_surface sphere { 0, 1 } probe -0.5
  count 5 macro M }
