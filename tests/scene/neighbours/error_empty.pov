// nearest() on an empty array (an into of no points) is an error at its line.
// expect-error: nearest: the array of points is empty
// expect-error-line: 7
#version 3.7;
#macro Nothing() #end
#layout { inside sphere { 0, 1 } count 0 into E macro Nothing }
#declare I = nearest(E, <0, 0, 0>);
