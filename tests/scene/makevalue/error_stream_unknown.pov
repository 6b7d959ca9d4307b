// makevalue: STREAM must be a stream made with seed(); 5 is not (only
// stream 0 exists here).
// expect-exit: nonzero
// expect-error: makevalue: STREAM must be a random stream made with seed\(\)
// expect-error-line: 9
#version 3.7;
#declare S = seed(1);
#declare Density = array[2] {1, 1}
#declare V = makevalue(Density, 0, 1, 5);
