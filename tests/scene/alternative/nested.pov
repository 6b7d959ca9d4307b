// #alternative nested in itself: in the chosen branch, in a skipped branch,
// in the last branch taken at V = C_n (reached by going back), in #else, and
// three deep; each level chooses with its own VALUE and its own sums.
// expect-exit: 0
// expect-debug: ^RESULT alternative-nested checks=20 failed=0$
#version 3.7;
global_settings { assumed_gamma 1 }
#include "checks.inc"

#macro Nested(V, W)
  #declare Ran = 0;
  #alternative (V)
    #case (0.5)
      #declare Ran = Ran * 10 + 1;
      #alternative (W)
        #case (0.3) #declare Ran = Ran * 10 + 3;
        #case (0.7) #declare Ran = Ran * 10 + 4;
        #else #declare Ran = Ran * 10 + 8;
      #end
      #declare Ran = Ran * 10 + 5;
    #case (0.5)
      #declare Ran = Ran * 10 + 2;
      #alternative (W)
        #case (0.6) #declare Ran = Ran * 10 + 6;
        #case (0.4) #declare Ran = Ran * 10 + 7;
      #end
      #declare Ran = Ran * 10 + 5;
    #else
      #declare Ran = Ran * 10 + 9;
      #alternative (W)
        #case (1) #declare Ran = Ran * 10 + 1;
        #else #declare Ran = Ran * 10 + 8;
      #end
  #end
#end
Nested(0.2, 0.1)   Check_Ran("outer 1, inner 1", Ran, 135)
Nested(0.2, 0.3)   Check_Ran("outer 1, inner 2 at its C_1", Ran, 145)
Nested(0.2, 1)     Check_Ran("outer 1, inner 2 at its C_n", Ran, 145)
Nested(0.2, 1.5)   Check_Ran("outer 1, inner #else", Ran, 185)
Nested(0.5, 0.1)   Check_Ran("outer 2 at C_1, inner 1", Ran, 265)
Nested(0.7, 0.6)   Check_Ran("outer 2, inner 2 at C_1", Ran, 275)
Nested(1, 1)       Check_Ran("outer and inner both at C_n (both go back)", Ran, 275)
Nested(1, 0.2)     Check_Ran("outer at C_n, inner 1", Ran, 265)
Nested(1, -1)      Check_Ran("outer at C_n, inner V < 0: nothing", Ran, 25)
Nested(-1, 0.5)    Check_Ran("outer #else, inner 1", Ran, 91)
Nested(2, 2)       Check_Ran("outer #else, inner #else", Ran, 98)

// Three deep, each level at its own C_n, with the level sums differing.
#macro Deep(A, B, C)
  #declare Ran = 0;
  #alternative (A)
    #case (0.25) #declare Ran = Ran * 10 + 1;
    #case (0.25)
      #declare Ran = Ran * 10 + 2;
      #alternative (B)
        #case (0.5) #declare Ran = Ran * 10 + 3;
        #case (0.5)
          #declare Ran = Ran * 10 + 4;
          #alternative (C)
            #case (0.125) #declare Ran = Ran * 10 + 5;
            #case (0.125) #declare Ran = Ran * 10 + 6;
          #end
      #end
  #end
#end
Deep(0.5, 1, 0.25)    Check_Ran("three deep at every C_n", Ran, 246)
Deep(0.3, 0.7, 0.1)   Check_Ran("three deep inside", Ran, 245)
Deep(0.3, 0.7, 0.3)   Check_Ran("three deep, innermost beyond its total", Ran, 24)
Deep(0.3, 0.2, 0.1)   Check_Ran("middle level branch 1", Ran, 23)
Deep(0.1, 1, 0.25)    Check_Ran("outer branch 1 skips the nest", Ran, 1)
Deep(0.6, 1, 0.25)    Check_Ran("outer beyond total skips the nest", Ran, 0)

// A nested #alternative inside a skipped branch is skipped whole, even with
// errors inside (negative probabilities, #range) and its own #else/#end.
#declare Ran = 0;
#alternative (0.75)
  #case (0.5)
    #alternative (0.1)
      #case (-1) #declare Ran = 1;
      #range (0, 1) #declare Ran = 2;
      #else #declare Ran = 3;
    #end
    #declare Ran = 4;
  #case (0.5)
    #declare Ran = Ran * 10 + 5;
#end
Check_Ran("nested in a skipped branch", Ran, 5)

// The same in the branch skipped before going back to the last branch.
#declare Ran = 0;
#alternative (1)
  #case (0.5)
    #alternative (0.1) #case (-1) #declare Ran = 1; #end
  #case (0.5)
    #alternative (0.1) #case (0.5) #declare Ran = Ran * 10 + 6; #end
    #declare Ran = Ran * 10 + 7;
  #else
    #alternative (0.1) #case (0.5) #declare Ran = Ran * 10 + 8; #end
#end
Check_Ran("going back past nested #alternative", Ran, 67)

// Nested in a loop in a branch.
#declare Count = 0;
#alternative (0.4)
  #case (1)
    #for (I, 0, 9)
      #alternative (I / 10)
        #case (0.3) #declare Count = Count + 1;
        #case (0.7) #declare Count = Count + 100;
      #end
    #end
#end
Check_Ran("nested in a #for in a branch", Count, 703)

Check_Report("alternative-nested")
