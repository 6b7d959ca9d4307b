// makevalue: the ordinates must be floats; an array of vectors is an error.
// expect-exit: nonzero
// expect-error: makevalue: element 0 of the density array is not a float
// expect-error-line: 8
#version 3.7;
#declare S = seed(1);
#declare Density = array[2] {<1, 0, 0>, <0, 1, 0>}
#declare V = makevalue(Density, 0, 1, S);
