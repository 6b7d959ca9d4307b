// #layout error: an unbounded CSG (intersection of half-spaces). It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: the object is unbounded
// expect-error-line: 9
#version 3.7;
#macro M(P) #end
#declare Wedge = intersection { plane { y, 0 } plane { x, 0 } }
#layout { inside Wedge
  count 5 macro M }
