// #alternative: #else straight after #alternative (VALUE) is an error.
// expect-exit: nonzero
// expect-error: #alternative must be followed by #case
// expect-error-line: 7
#version 3.7;
#alternative (0.5)
  #else #declare A = 1;
#end
