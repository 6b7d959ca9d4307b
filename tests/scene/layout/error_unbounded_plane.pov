// #layout error: an unbounded object (a plane). It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: the object is unbounded \(infinite, e\.g\. a plane\); clip it or bound it, e\.g\. intersect it with a box
// expect-error-line: 8
#version 3.7;
#macro M(P) #end
#layout { on_top plane { y, 0 }
  count 5 macro M }
