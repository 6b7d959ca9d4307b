// #alternative: which branch runs for VALUE at and around the cumulative
// bounds C_i (spec section 2): C_(i-1) <= V < C_i runs branch i, the last
// branch also takes V = C_n, a total within 1e-9 of 1 counts as 1, #else runs
// outside [0, C_n], and without #else nothing runs there.
// expect-exit: 0
// expect-debug: ^RESULT alternative-boundaries checks=82 failed=0$
#version 3.7;
global_settings { assumed_gamma 1 }
#include "checks.inc"

// Ran collects the branches that ran as digits, in order (0: none; 9: #else).
#macro Paper_60_40(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0.60) #declare Ran = Ran * 10 + 1;
    #case (0.40) #declare Ran = Ran * 10 + 2;
  #end
#end

#macro Paper_60_40_Else(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0.60) #declare Ran = Ran * 10 + 1;
    #case (0.40) #declare Ran = Ran * 10 + 2;
    #else #declare Ran = Ran * 10 + 9;
  #end
#end

// Exact binary fractions: the bounds 0.5, 0.75, 1 are exact.
#macro Quarters(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0.5) #declare Ran = Ran * 10 + 1;
    #case (0.25) #declare Ran = Ran * 10 + 2;
    #case (0.25) #declare Ran = Ran * 10 + 3;
  #end
#end

// Ten times 0.1 adds up to 0.9999999999999999 in doubles, which counts as 1.
// Ran collects two digits per branch here.
#macro Tenths(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0.1) #declare Ran = Ran * 100 + 1;
    #case (0.1) #declare Ran = Ran * 100 + 2;
    #case (0.1) #declare Ran = Ran * 100 + 3;
    #case (0.1) #declare Ran = Ran * 100 + 4;
    #case (0.1) #declare Ran = Ran * 100 + 5;
    #case (0.1) #declare Ran = Ran * 100 + 6;
    #case (0.1) #declare Ran = Ran * 100 + 7;
    #case (0.1) #declare Ran = Ran * 100 + 8;
    #case (0.1) #declare Ran = Ran * 100 + 9;
    #case (0.1) #declare Ran = Ran * 100 + 10;
  #end
#end

#macro Tenths_Else(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0.1) #declare Ran = Ran * 100 + 1;
    #case (0.1) #declare Ran = Ran * 100 + 2;
    #case (0.1) #declare Ran = Ran * 100 + 3;
    #case (0.1) #declare Ran = Ran * 100 + 4;
    #case (0.1) #declare Ran = Ran * 100 + 5;
    #case (0.1) #declare Ran = Ran * 100 + 6;
    #case (0.1) #declare Ran = Ran * 100 + 7;
    #case (0.1) #declare Ran = Ran * 100 + 8;
    #case (0.1) #declare Ran = Ran * 100 + 9;
    #case (0.1) #declare Ran = Ran * 100 + 10;
    #else #declare Ran = Ran * 100 + 99;
  #end
#end

// A total of 0.5: C_n = 0.5 belongs to the last branch, (0.5, 1] to #else.
#macro Half(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0.25) #declare Ran = Ran * 10 + 1;
    #case (0.25) #declare Ran = Ran * 10 + 2;
  #end
#end

#macro Half_Else(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0.25) #declare Ran = Ran * 10 + 1;
    #case (0.25) #declare Ran = Ran * 10 + 2;
    #else #declare Ran = Ran * 10 + 9;
  #end
#end

// 0.6 and 0.4: both bounds, the inside, V = 0 and just outside.
Paper_60_40(0)         Check_Ran("60/40 V=0", Ran, 1)
Paper_60_40(0.3)       Check_Ran("60/40 V=0.3", Ran, 1)
Paper_60_40(0.6 - 1e-12) Check_Ran("60/40 V=C_1-1e-12", Ran, 1)
Paper_60_40(0.6)       Check_Ran("60/40 V=C_1", Ran, 2)
Paper_60_40(0.8)       Check_Ran("60/40 V=0.8", Ran, 2)
Paper_60_40(1 - 1e-12) Check_Ran("60/40 V=1-1e-12", Ran, 2)
Paper_60_40(1)         Check_Ran("60/40 V=1", Ran, 2)
Paper_60_40(-1e-12)    Check_Ran("60/40 V=-1e-12", Ran, 0)
Paper_60_40(-0.5)      Check_Ran("60/40 V=-0.5", Ran, 0)
Paper_60_40(1 + 1e-12) Check_Ran("60/40 V=1+1e-12", Ran, 0)
Paper_60_40(2)         Check_Ran("60/40 V=2", Ran, 0)

Paper_60_40_Else(0)         Check_Ran("60/40+else V=0", Ran, 1)
Paper_60_40_Else(0.6)       Check_Ran("60/40+else V=C_1", Ran, 2)
Paper_60_40_Else(1)         Check_Ran("60/40+else V=1", Ran, 2)
Paper_60_40_Else(-1e-12)    Check_Ran("60/40+else V=-1e-12", Ran, 9)
Paper_60_40_Else(-3)        Check_Ran("60/40+else V=-3", Ran, 9)
Paper_60_40_Else(1 + 1e-12) Check_Ran("60/40+else V=1+1e-12", Ran, 9)
Paper_60_40_Else(7)         Check_Ran("60/40+else V=7", Ran, 9)

// Exact bounds.
Quarters(0)           Check_Ran("quarters V=0", Ran, 1)
Quarters(0.5)         Check_Ran("quarters V=0.5", Ran, 2)
Quarters(0.75)        Check_Ran("quarters V=0.75", Ran, 3)
Quarters(0.875)       Check_Ran("quarters V=0.875", Ran, 3)
Quarters(1)           Check_Ran("quarters V=1", Ran, 3)
Quarters(1.25)        Check_Ran("quarters V=1.25", Ran, 0)

// Tenths: every bound C_i, summed in the same order, starts branch i + 1;
// just below it still belongs to branch i.
#declare C = 0;
#for (I, 1, 9)
  #declare C = C + 0.1;
  Tenths(C)         Check_Ran(concat("tenths V=C_", str(I, 0, 0)), Ran, I + 1)
  Tenths(C - 1e-12) Check_Ran(concat("tenths V=C_", str(I, 0, 0), "-1e-12"), Ran, I)
#end
#declare C = C + 0.1;
Check(concat("tenths C_10 = ", str(C, 0, 17), " differs from 1 in doubles"), (C < 1 & abs(C - 1) < 1e-9))
Tenths(C)           Check_Ran("tenths V=C_10", Ran, 10)
Tenths(1)           Check_Ran("tenths V=1 (total counts as 1)", Ran, 10)
Tenths(0)           Check_Ran("tenths V=0", Ran, 1)
Tenths(1 + 1e-12)   Check_Ran("tenths V=1+1e-12", Ran, 0)
Tenths(-1e-12)      Check_Ran("tenths V=-1e-12", Ran, 0)
Tenths_Else(1)      Check_Ran("tenths+else V=1", Ran, 10)
Tenths_Else(C)      Check_Ran("tenths+else V=C_10", Ran, 10)
Tenths_Else(0.05)   Check_Ran("tenths+else V=0.05", Ran, 1)
Tenths_Else(1 + 1e-12) Check_Ran("tenths+else V=1+1e-12", Ran, 99)
Tenths_Else(-1e-12) Check_Ran("tenths+else V=-1e-12", Ran, 99)

// A total that is not 1.
Half(0.25)          Check_Ran("half V=0.25", Ran, 2)
Half(0.5)           Check_Ran("half V=C_n=0.5", Ran, 2)
Half(0.5 + 1e-12)   Check_Ran("half V=0.5+1e-12", Ran, 0)
Half(1)             Check_Ran("half V=1", Ran, 0)
Half_Else(0.5)      Check_Ran("half+else V=C_n", Ran, 2)
Half_Else(0.75)     Check_Ran("half+else V=0.75", Ran, 9)
Half_Else(1)        Check_Ran("half+else V=1", Ran, 9)
Half_Else(-0.25)    Check_Ran("half+else V=-0.25", Ran, 9)
Half_Else(0)        Check_Ran("half+else V=0", Ran, 1)

// A total within 1e-9 of 1, from above and from below, counts as exactly 1.
#macro Near_One(V, Total)
  #declare Ran = 0;
  #alternative (V)
    #case (0.5) #declare Ran = Ran * 10 + 1;
    #case (Total - 0.5) #declare Ran = Ran * 10 + 2;
    #else #declare Ran = Ran * 10 + 9;
  #end
#end
Near_One(1, 1 - 5e-10)          Check_Ran("total 1-5e-10, V=1", Ran, 2)
Near_One(1 - 2e-10, 1 - 5e-10)  Check_Ran("total 1-5e-10, V=1-2e-10", Ran, 2)
Near_One(1 + 1e-12, 1 - 5e-10)  Check_Ran("total 1-5e-10, V=1+1e-12", Ran, 9)
Near_One(1, 1 + 5e-10)          Check_Ran("total 1+5e-10, V=1", Ran, 2)
Near_One(1 + 2e-10, 1 + 5e-10)  Check_Ran("total 1+5e-10, V=1+2e-10", Ran, 2)
Near_One(1, 1 - 2e-9)           Check_Ran("total 1-2e-9 (not 1), V=1", Ran, 9)
Near_One(1 - 2e-9, 1 - 2e-9)    Check_Ran("total 1-2e-9, V=C_n", Ran, 2)

// Zero-probability branches take no VALUE, except that the last branch as
// written takes VALUE = C_n (the contract's rule), even with probability 0.
#macro Zero_Middle(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0.5) #declare Ran = Ran * 10 + 1;
    #case (0)   #declare Ran = Ran * 10 + 2;
    #case (0.5) #declare Ran = Ran * 10 + 3;
  #end
#end
#macro Zero_First(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0)   #declare Ran = Ran * 10 + 1;
    #case (1)   #declare Ran = Ran * 10 + 2;
  #end
#end
#macro Zero_Last(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0.5) #declare Ran = Ran * 10 + 1;
    #case (0.5) #declare Ran = Ran * 10 + 2;
    #case (0)   #declare Ran = Ran * 10 + 3;
    #else #declare Ran = Ran * 10 + 9;
  #end
#end
#macro All_Zero(V)
  #declare Ran = 0;
  #alternative (V)
    #case (0) #declare Ran = Ran * 10 + 1;
    #case (0) #declare Ran = Ran * 10 + 2;
    #else #declare Ran = Ran * 10 + 9;
  #end
#end
Zero_Middle(0.5)   Check_Ran("zero middle V=0.5", Ran, 3)
Zero_Middle(0.25)  Check_Ran("zero middle V=0.25", Ran, 1)
Zero_Middle(1)     Check_Ran("zero middle V=1", Ran, 3)
Zero_First(0)      Check_Ran("zero first V=0", Ran, 2)
Zero_First(1)      Check_Ran("zero first V=1", Ran, 2)
Zero_Last(0.75)    Check_Ran("zero last V=0.75", Ran, 2)
Zero_Last(1)       Check_Ran("zero last V=1 = C_n goes to the last branch as written", Ran, 3)
Zero_Last(1.5)     Check_Ran("zero last V=1.5", Ran, 9)
All_Zero(0)        Check_Ran("all zero V=0 = C_n: the last branch", Ran, 2)
All_Zero(0.5)      Check_Ran("all zero V=0.5: #else", Ran, 9)

// A single branch with probability 1.
#macro Single(V)
  #declare Ran = 0;
  #alternative (V) #case (1) #declare Ran = 1; #end
#end
Single(0)   Check_Ran("single V=0", Ran, 1)
Single(1)   Check_Ran("single V=1", Ran, 1)
Single(1.5) Check_Ran("single V=1.5", Ran, 0)

Check_Report("alternative-boundaries")
