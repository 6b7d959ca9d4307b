// #layout error: a union with an inverse member is unbounded; an
// intersection with a bounded member is not (the second layout would run).
// expect-exit: nonzero
// expect-error: error_unbounded_union_with_inverse\.pov' line 10: Parse Error: #layout: the object's inside is unbounded
// expect-debug: ^bounded intersection: 3 points$
#version 3.7;
#macro M(P) #end
#layout { inside intersection { box { -1, 1 } sphere { 0, 0.5 inverse } } count 3 into A macro M }
#debug concat("bounded intersection: ", str(dimension_size(A, 1), 0, 0), " points\n")
#layout { inside union { box { -1, 1 } sphere { 3*x, 0.5 inverse } } count 3 macro M }
