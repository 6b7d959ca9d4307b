// stable with stream is an error at 'stable'.
// expect-error: #layout: 'stable' needs 'seed S', not 'stream'
// expect-error-line: 8
#version 3.7;
#macro M(P) #end
#declare S = seed(3);
#layout { inside sphere { 0, 1 } count 5 stream S
  stable macro M }
