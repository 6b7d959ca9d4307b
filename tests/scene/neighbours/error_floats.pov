// An array of floats is not an array of points.
// expect-error: nearest: the array must hold vectors \(3-D points\); element 0 is not a vector
// expect-error-line: 6
#version 3.7;
#declare P = array[3] {1, 2, 3}
#declare I = nearest(P, <0, 0, 0>);
