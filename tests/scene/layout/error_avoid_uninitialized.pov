// #layout error (section 4): avoid with an array holding an uninitialised element. A parse error naming #layout, at the line written.
// expect-error: #layout: element 1 of the 'avoid' array is uninitialized
// expect-error-line: 9
#version 3.7;
#macro M() #end
#declare A = array[2];
#declare A[0] = <0, 0, 0>;
#layout { inside box { 0, 1 } count 5
  avoid A distance 1
  macro M }
