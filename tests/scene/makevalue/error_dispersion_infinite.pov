// makevalue: DISPERSION 1/0 is an error, not a NaN result.
// expect-exit: nonzero
// expect-error: makevalue: CENTRE and DISPERSION must be finite numbers \(they are 0 and
// expect-error-line: 8
#version 3.7;
#declare S = seed(1);
#declare D = array[2] {1, 1};
#declare V = makevalue(D, 0, 1/0, S);
