// stable given twice.
// expect-error: #layout: 'stable' given twice
// expect-error-line: 7
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 5 seed 1 stable
  stable macro M }
