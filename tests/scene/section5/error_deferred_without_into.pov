// deferred needs into.
// expect-error: #layout: 'deferred' needs 'into POINTS'
// expect-error-line: 7
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 5
  deferred macro M }
