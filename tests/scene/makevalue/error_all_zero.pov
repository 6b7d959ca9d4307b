// makevalue: a density that is zero everywhere is an error.
// expect-exit: nonzero
// expect-error: makevalue: invalid density array: all ordinates are zero
// expect-error-line: 8
#version 3.7;
#declare S = seed(1);
#declare Density = array[5] {0, 0, 0, 0, 0}
#declare V = makevalue(Density, 0, 1, S);
