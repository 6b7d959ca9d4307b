// A negative R is an error.
// expect-error: count_within: the distance R must not be negative \(it is -0.5\)
// expect-error-line: 6
#version 3.7;
#declare P = array[2] {<0, 0, 0>, <1, 0, 0>}
#declare C = count_within(P, <0, 0, 0>, -0.5);
