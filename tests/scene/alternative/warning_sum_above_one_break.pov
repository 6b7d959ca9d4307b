// #alternative: the sum includes the #case clauses after a #break and after
// the chosen branch, so the warning does not depend on VALUE.
// expect-exit: 0
// expect-warning: #alternative at line 8: the #case probabilities sum to 1\.5, more than 1
#version 3.7;
global_settings { assumed_gamma 1 }
#declare A = 0;
#alternative (0.1)
  #case (1) #declare A = 1; #break #declare A = 2;
  #case (0.5) #declare A = 3;
#end
#if (A != 1) #error "branch 1 must have run" #end
