// #layout error: a placement without an object. It is a parse error naming
// #layout, with the file and the line of the offending text.
// expect-exit: nonzero
// expect-error: #layout: expected an object \(an identifier or an object statement\) after the placement
// expect-error-line: 9
#version 3.7;
#macro M(P) #end
#layout { on_surface
  count 5 macro M }
