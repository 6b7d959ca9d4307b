// K < 1 is an error.
// expect-error: nearest: K must be an integer from 1 to the size of the array, 2 \(it is 0\)
// expect-error-line: 6
#version 3.7;
#declare P = array[2] {<0, 0, 0>, <1, 0, 0>}
#declare I = nearest(P, <0, 0, 0>, 0);
