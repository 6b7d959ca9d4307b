// #alternative: a missing #end found while skipping branches (no branch
// chosen yet: V = C_n, so the last branch waits for the #end).
// expect-exit: nonzero
// expect-error: End of file reached but #end expected for the #alternative at line 7
// expect-error-line: 10
#version 3.7;
#alternative (1)
  #case (0.5) #declare A = 1;
  #case (0.5) #declare A = 2;
  #declare B = 3;
