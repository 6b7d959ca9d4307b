// A 2-D array is an error.
// expect-error: count_within: the array of points must be one-dimensional; this one has 2 dimensions
// expect-error-line: 6
#version 3.7;
#declare P = array[2][2] {{<0, 0, 0>, <1, 0, 0>}, {<0, 1, 0>, <0, 0, 1>}}
#declare C = count_within(P, <0, 0, 0>, 1);
