// A deferred layout's macro with a fifth parameter (Accept) is an error at the macro's name.
// expect-error: #layout: macro 'M' has 5 parameters; a deferred layout's macro takes at most 4 \(Point, Normal, Colour, Index\)
// expect-error-line: 7
#version 3.7;
#macro M(P, N, C, I, Accept) #end
#layout { inside sphere { 0, 1 } count 5 into Pts deferred
  macro M }
