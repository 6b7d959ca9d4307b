// #alternative: #else must be the last clause.
// expect-exit: nonzero
// expect-error: #case after #else in #alternative
// expect-error-line: 9
#version 3.7;
#alternative (2)
  #case (0.5) #declare A = 1;
  #else #declare A = 9;
  #case (0.5) #declare A = 2;
#end
