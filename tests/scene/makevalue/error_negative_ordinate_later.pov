// makevalue: an ordinate made negative after earlier successful calls (the
// cached table must not hide it).
// expect-exit: nonzero
// expect-error: makevalue: element 1 of the density array is negative \(-2\)
// expect-error-line: 12
#version 3.7;
#declare S = seed(1);
#declare Density = array[3] {0, 1, 0}
#declare V = makevalue(Density, 0, 1, S);
#declare V = makevalue(Density, 0, 1, S);
#declare Density[1] = -2;
#declare V = makevalue(Density, 0, 1, S);
