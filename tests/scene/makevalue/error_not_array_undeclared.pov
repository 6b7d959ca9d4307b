// makevalue: an undeclared identifier as DENSITY_ARRAY is an error.
// expect-exit: nonzero
// expect-error: makevalue: the first parameter must be an array of floats
// expect-error-line: 7
#version 3.7;
#declare S = seed(1);
#declare V = makevalue(No_Such_Density, 0, 1, S);
