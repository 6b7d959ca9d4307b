// makevalue: a negative ordinate is an error that names the element.
// expect-exit: nonzero
// expect-error: makevalue: element 2 of the density array is negative \(-0\.5\)
// expect-error-line: 8
#version 3.7;
#declare S = seed(1);
#declare Density = array[4] {0, 1, -0.5, 1}
#declare V = makevalue(Density, 0, 1, S);
