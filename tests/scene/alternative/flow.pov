// #alternative: exactly one branch runs, a branch ends at the next #case,
// #else or #end (no fall-through), #break ends it early, and the branches not
// taken are skipped as a false #if is: nothing in them is evaluated.
// expect-exit: 0
// expect-debug: ^RESULT alternative-flow checks=26 failed=0$
#version 3.7;
global_settings { assumed_gamma 1 }
#include "checks.inc"

// No fall-through, for each branch, including the last one taken at V = C_n
// (which the parser reaches by going back after it has skipped it).
#macro Three(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0.25) #declare Ran = Ran * 10 + 1;
    #case (0.25) #declare Ran = Ran * 10 + 2;
    #case (0.5)  #declare Ran = Ran * 10 + 3;
    #else        #declare Ran = Ran * 10 + 9;
  #end
  #declare Ran = Ran * 10 + 5; // after #end: always runs, exactly once
#end
Three(0.1)  Check_Ran("V=0.1", Ran, 15)
Three(0.3)  Check_Ran("V=0.3", Ran, 25)
Three(0.6)  Check_Ran("V=0.6", Ran, 35)
Three(1)    Check_Ran("V=1 (C_n)", Ran, 35)
Three(-1)   Check_Ran("V=-1", Ran, 95)

// #break ends the branch; what follows it in the branch does not run, and
// neither do the later branches; parsing resumes after #end.
#macro With_Break(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0.5)
      #declare Ran = Ran * 10 + 1;
      #break
      #declare Ran = Ran * 10 + 7;
    #case (0.5)
      #declare Ran = Ran * 10 + 2;
      #if (true)
        #break
      #end
      #declare Ran = Ran * 10 + 7;
    #else
      #declare Ran = Ran * 10 + 9;
      #break
      #declare Ran = Ran * 10 + 7;
  #end
  #declare Ran = Ran * 10 + 5;
#end
With_Break(0.2) Check_Ran("#break in branch 1", Ran, 15)
With_Break(0.7) Check_Ran("#break inside #if in branch 2", Ran, 25)
With_Break(1)   Check_Ran("#break in the last branch at V = C_n", Ran, 25)
With_Break(3)   Check_Ran("#break in #else", Ran, 95)

// #break in a loop inside a branch ends the loop, not the branch.
#declare Ran = 0;
#alternative (0.5)
  #case (1)
    #declare I = 0;
    #while (true)
      #declare I = I + 1;
      #if (I = 3) #break #end
    #end
    #declare Ran = I;
#end
Check_Ran("#break ends a #while inside a branch", Ran, 3)

// Branches not taken are skipped unevaluated: undefined identifiers, broken
// expressions and even negative-looking text in them are never parsed.
#declare Ran = 0;
#alternative (0.9)
  #case (0.5) #declare Ran = Undefined_Identifier + 1; this is not SDL at all {
  #case (0.5) #declare Ran = 2;
#end
Check_Ran("skipped branch is not parsed", Ran, 2)

#declare Ran = 0;
#alternative (0.1)
  #case (0.5) #declare Ran = 1;
  #case (0.5) #declare Ran = Undefined_Identifier; #error "branch 2 must not run"
  #else #error "#else must not run"
#end
Check_Ran("later branches and #else are skipped", Ran, 1)

// A #switch inside a branch keeps its own #case clauses; so does one inside
// a skipped branch.
#macro Switch_Inside(V, K)
  #declare Ran = 0;
  #alternative (V)
    #case (0.5)
      #switch (K)
        #case (1) #declare Ran = Ran * 10 + 1; #break
        #case (2) #declare Ran = Ran * 10 + 2; #break
        #else #declare Ran = Ran * 10 + 3;
      #end
      #declare Ran = Ran * 10 + 4;
    #case (0.5)
      #switch (K)
        #case (1) #declare Ran = Ran * 10 + 6; #break
        #range (2, 3) #declare Ran = Ran * 10 + 7; #break
      #end
      #declare Ran = Ran * 10 + 8;
  #end
#end
Switch_Inside(0.1, 1) Check_Ran("#switch in branch 1, case 1", Ran, 14)
Switch_Inside(0.1, 2) Check_Ran("#switch in branch 1, case 2", Ran, 24)
Switch_Inside(0.1, 5) Check_Ran("#switch in branch 1, else", Ran, 34)
Switch_Inside(0.9, 1) Check_Ran("#switch in branch 2, case 1", Ran, 68)
Switch_Inside(0.9, 3) Check_Ran("#switch in branch 2, range", Ran, 78)
Switch_Inside(1, 2)   Check_Ran("#switch in the last branch at V = C_n", Ran, 78)

// #alternative inside #if / #else / #switch branches that are skipped: not
// evaluated at all (a negative probability there is no error).
#declare Ran = 0;
#if (false)
  #alternative (0.5)
    #case (-1) #declare Ran = 1;
    #range (0, 1) #declare Ran = 2;
  #end
  #declare Ran = 3;
#else
  #declare Ran = Ran * 10 + 4;
#end
Check_Ran("#alternative in a false #if", Ran, 4)

#declare Ran = 0;
#if (true)
  #declare Ran = 1;
#else
  #alternative (0.5) #case (-1) #declare Ran = 2; #end
#end
Check_Ran("#alternative in a skipped #else", Ran, 1)

#declare Ran = 0;
#switch (2)
  #case (1)
    #alternative (0.5) #case (-1) #declare Ran = 1; #else #declare Ran = 2; #end
  #break
  #case (2)
    #alternative (0.5) #case (1) #declare Ran = 3; #else #declare Ran = 4; #end
  #break
#end
Check_Ran("#alternative in #switch cases", Ran, 3)

#declare Ran = 0;
#ifdef (Not_Declared_Anywhere)
  #alternative (rand(Not_A_Stream)) #case (0.5) #declare Ran = 1; #end
#end
Check_Ran("#alternative in a false #ifdef", Ran, 0)

// A macro declared with an #alternative runs nothing until invoked.
#declare Ran = 0;
#macro Declared_Only()
  #alternative (0.5) #case (1) #declare Ran = 1; #end
#end
Check_Ran("declaring a macro runs nothing", Ran, 0)
Declared_Only()
Check_Ran("invoking it runs the branch", Ran, 1)

// The value is evaluated once, before the first #case.
#declare S = seed(5);
#declare T = seed(5);
#declare Ran = 0;
#alternative (rand(S))
  #case (0.5) #declare Ran = 1;
  #case (0.5) #declare Ran = 2;
#end
#declare U = rand(T);
Check("VALUE drawn once: next draws agree", (rand(S) = rand(T)))
Check_Ran("branch for that VALUE", Ran, (U < 0.5 ? 1 : 2))

Check_Report("alternative-flow")
