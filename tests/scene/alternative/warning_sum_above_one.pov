// #alternative: probabilities that sum to more than 1 are a warning that
// names the line of the #alternative, not an error; the branches still run
// by the cumulative rule (branch 2 takes [0.7, 1.4], so branch 3, which
// starts past 1, never runs for VALUE = rand()).
// expect-exit: 0
// expect-warning: #alternative at line 13: the #case probabilities sum to 1\.6, more than 1
// expect-debug: ^RESULT alternative-warning checks=3 failed=0$
#version 3.7;
global_settings { assumed_gamma 1 }
#include "checks.inc"
#macro Over(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0.7) #declare Ran = Ran * 10 + 1;
    #case (0.7) #declare Ran = Ran * 10 + 2;
    #case (0.2) #declare Ran = Ran * 10 + 3;
  #end
#end
Over(0.5) Check_Ran("V=0.5", Ran, 1)
Over(1)   Check_Ran("V=1", Ran, 2)
Over(1.5) Check_Ran("V=1.5 (branch 3 starts past 1)", Ran, 3)
Check_Report("alternative-warning")
