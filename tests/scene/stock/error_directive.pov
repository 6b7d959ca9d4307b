// #error stops the parse with a nonzero exit status.
// expect-error: Parse halted by #error directive: stop here
// expect-error-line: 6
// expect-exit: nonzero
#version 3.7;
#error "stop here"
