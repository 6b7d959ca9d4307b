// deferred given twice.
// expect-error: #layout: 'deferred' given twice
// expect-error-line: 7
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 5 into Pts deferred
  deferred macro M }
