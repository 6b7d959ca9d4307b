// An error in an included file names that file and its line.
// expect-error: require semi-colon
// expect-error-file: broken\.inc$
// expect-error-line: 3
#version 3.7;
#include "broken.inc"
