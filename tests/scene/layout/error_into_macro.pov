// #layout error: 'into' names a macro, which the array would replace.
// expect-exit: nonzero
// expect-error: #layout: 'into M' names a macro
// expect-error-line: 7
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 5 into M macro M }
