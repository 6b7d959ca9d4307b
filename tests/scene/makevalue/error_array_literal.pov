// makevalue: an inline array literal as DENSITY_ARRAY says that an array
// identifier is needed.
// expect-exit: nonzero
// expect-error: makevalue: the first parameter needs an array identifier, not an array literal; #declare the density array first, then pass its name\.
// expect-error-line: 8
#version 3.7;
#declare S = seed(1);
#declare V = makevalue(array[2] {1, 1}, 0, 1, S);
