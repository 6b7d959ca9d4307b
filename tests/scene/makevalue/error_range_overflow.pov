// makevalue: a CENTRE and DISPERSION whose range passes the largest float
// is an error, not an infinite result.
// expect-exit: nonzero
// expect-error: makevalue: the range CENTRE - DISPERSION to CENTRE \+ DISPERSION \(1e\+308 - 1e\+308 to 1e\+308 \+ 1e\+308\) is beyond the largest float\.
// expect-error-line: 9
#version 3.7;
#declare S = seed(1);
#declare D = array[2] {1, 1};
#declare V = makevalue(D, 1e308, 1e308, S);
