// The first parameter must be an array.
// expect-error: nearest: the first parameter must be a one-dimensional array of vectors
// expect-error-line: 6
#version 3.7;
#declare V = <1, 2, 3>;
#declare I = nearest(V, <0, 0, 0>);
