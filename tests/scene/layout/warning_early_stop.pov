// Stopping early is a warning, not an error: it names the layout's line and
// says how many of N were found; parsing goes on and the found points are
// used. An impossible min_distance (one point fits in the unit box), and a
// tries too small for a thin object.
// expect-exit: 0
// expect-warning: warning_early_stop.pov' line 16: Parse Warning: #layout at line 16: gave up after 1000 unsuccessful tries in a row; found 1 of 5 points\.
// expect-warning: warning_early_stop.pov' line 19: Parse Warning: #layout at line 19: gave up after 2 unsuccessful tries in a row; found \d+ of 1000 points\.
// expect-debug: ^#layout at line 16: inside placed 1 of 5 points in 1001 tries
// expect-debug: early stop parsing goes on PASS$
#version 3.7;
#include "layout_check.inc"
global_settings { assumed_gamma 1 }

#macro Dot(P) sphere { P, 0.01 } #end
// Any two points of the unit box are closer than 2.
#layout { inside box { 0, 1 } count 5 min_distance 2 tries 1000 seed 1
  into One macro Dot }
// A thin shell fills 2 % of its box: two misses in a row come soon.
#layout { inside difference { sphere { 0, 1 } sphere { 0, 0.99 } }
  count 1000 tries 2 seed 1 into Some macro Dot }
Check("early stop parsing goes on", ((dimension_size(One, 1) = 1) & (dimension_size(Some, 1) < 1000)))
