// makevalue: a STREAM that is not a whole number is not a stream.
// expect-exit: nonzero
// expect-error: makevalue: STREAM must be a random stream made with seed\(\)
// expect-error-line: 8
#version 3.7;
#declare S = seed(1);
#declare Density = array[2] {1, 1}
#declare V = makevalue(Density, 0, 1, S + 0.5);
