// makevalue: an array of strings is an error too.
// expect-exit: nonzero
// expect-error: makevalue: element 0 of the density array is not a float
// expect-error-line: 8
#version 3.7;
#declare S = seed(1);
#declare Density = array[3] {"low", "high", "low"}
#declare V = makevalue(Density, 0, 1, S);
