// #alternative: the clause after #alternative (VALUE) must be a #case.
// expect-exit: nonzero
// expect-error: #alternative must be followed by #case
// expect-error-line: 7
#version 3.7;
#alternative (0.5)
  sphere { 0, 1 }
  #case (1) #declare A = 1;
#end
