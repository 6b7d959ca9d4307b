// makevalue: DISPERSION must not be negative.
// expect-exit: nonzero
// expect-error: makevalue: DISPERSION must not be negative \(it is -3\)
// expect-error-line: 8
#version 3.7;
#declare S = seed(1);
#declare Density = array[2] {1, 1}
#declare V = makevalue(Density, 10, -3, S);
