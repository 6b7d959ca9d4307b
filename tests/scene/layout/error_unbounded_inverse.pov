// #layout error: an inverse object is unbounded (all space but the sphere),
// though its bounding box is the sphere's.
// expect-exit: nonzero
// expect-error: error_unbounded_inverse\.pov' line 7: Parse Error: #layout: the object's inside is unbounded \(an inverse object, or a union with one\); 'inside' needs a bounded solid: intersect it with a box\.
#version 3.7;
#macro M(P) #end
#layout { inside object { sphere { 0, 1 } inverse } count 3 macro M }
