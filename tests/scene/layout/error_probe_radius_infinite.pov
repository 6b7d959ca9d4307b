// #layout error: an infinite probe RADIUS (1e400) is not "positive" but infinite.
// expect-exit: nonzero
// expect-error: error_probe_radius_infinite\.pov' line 6: Parse Error: #layout: the probe RADIUS must be a finite number \(it is inf\)\.
#version 3.7;
#macro M(P) #end
#layout { on_surface sphere { 0, 1 } probe 1e400 count 2 macro M }
