// #alternative: a second #else is a parse error.
// expect-exit: nonzero
// expect-error: Mis-matched '#else': #alternative has only one #else
// expect-error-line: 9
#version 3.7;
#alternative (2)
  #case (1) #declare A = 1;
  #else #declare A = 9;
  #else #declare A = 8;
#end
