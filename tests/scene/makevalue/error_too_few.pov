// makevalue: the density array needs at least 2 ordinates.
// expect-exit: nonzero
// expect-error: makevalue: the density array needs at least 2 elements; this one has 1
// expect-error-line: 8
#version 3.7;
#declare S = seed(1);
#declare Density = array[1] {1}
#declare V = makevalue(Density, 0, 1, S);
