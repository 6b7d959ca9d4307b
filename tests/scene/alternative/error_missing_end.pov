// #alternative: a missing #end is a parse error at the end of the file
// (here the chosen branch runs into the end of the file).
// expect-exit: nonzero
// expect-error: End of file reached but #end expected for the #alternative at line 7
// expect-error-line: 9
#version 3.7;
#alternative (0.2)
  #case (0.5) #declare A = 1;
  #case (0.5) #declare A = 2;
