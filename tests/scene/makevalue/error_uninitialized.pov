// makevalue: every element must be initialised; here element 1 is not.
// expect-exit: nonzero
// expect-error: makevalue: element 1 of the density array is uninitiali[sz]ed
// expect-error-line: 10
#version 3.7;
#declare S = seed(1);
#declare Density = array[3]
#declare Density[0] = 1;
#declare Density[2] = 1;
#declare V = makevalue(Density, 0, 1, S);
