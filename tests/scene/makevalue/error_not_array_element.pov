// makevalue: an element of an array is a float, not an array.
// expect-exit: nonzero
// expect-error: makevalue: the first parameter must be an array of floats
// expect-error-line: 8
#version 3.7;
#declare S = seed(1);
#declare Density = array[3] {1, 2, 1}
#declare V = makevalue(Density[1], 0, 1, S);
