// makevalue: DENSITY_ARRAY must be an array identifier; a float is an error.
// expect-exit: nonzero
// expect-error: makevalue: the first parameter must be an array of floats
// expect-error-line: 8
#version 3.7;
#declare S = seed(1);
#declare Density = 5;
#declare V = makevalue(Density, 0, 1, S);
