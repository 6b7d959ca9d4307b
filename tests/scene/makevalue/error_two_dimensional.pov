// makevalue: the density array must be one-dimensional.
// expect-exit: nonzero
// expect-error: makevalue: the density array must be one-dimensional; this one has 2 dimensions
// expect-error-line: 8
#version 3.7;
#declare S = seed(1);
#declare Density = array[2][3] { {0, 1, 0}, {1, 1, 1} }
#declare V = makevalue(Density, 0, 1, S);
