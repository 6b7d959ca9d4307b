// makevalue: with no seed() at all, no stream exists; 0 is not a stream.
// expect-exit: nonzero
// expect-error: makevalue: STREAM must be a random stream made with seed\(\)
// expect-error-line: 7
#version 3.7;
#declare Density = array[2] {1, 1}
#declare V = makevalue(Density, 0, 1, 0);
