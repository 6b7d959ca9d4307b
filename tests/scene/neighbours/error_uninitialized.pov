// An uninitialised element is an error naming it.
// expect-error: nearest: element 1 of the array of points is uninitialized
// expect-error-line: 8
#version 3.7;
#declare P = array[3];
#declare P[0] = <0, 0, 0>;
#declare P[2] = <1, 0, 0>;
#declare I = nearest(P, <0, 0, 0>);
