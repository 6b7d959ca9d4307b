// stable without seed is an error at 'stable'.
// expect-error: #layout: 'stable' needs 'seed S': each candidate's numbers
// expect-error-line: 7
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 5
  stable macro M }
