// #alternative frequencies: 100 000 draws of VALUE = rand(S) (fixed seeds)
// for several probability lists; each branch's count n_i must lie within
// 4.5 sigma of N p_i, sigma = sqrt(N p_i (1 - p_i)) (binomial). A branch
// with probability 0 must never run; with a total of 0.5, #else takes the
// rest. For a correct implementation a single |z| > 4.5 has probability
// 6.8e-6; the seeds are fixed, so the result is deterministic.
// expect-exit: 0
// expect-debug: ^RESULT alternative-frequencies checks=21 failed=0$
#version 3.7;
global_settings { assumed_gamma 1 }
#include "checks.inc"

#declare N = 100000;

#macro Within(Name, Count, P)
  #local Sigma = sqrt(N * P * (1 - P));
  #local Z = (Count - N * P) / Sigma;
  #debug concat("  ", Name, ": n = ", str(Count, 0, 0), ", N p = ", str(N * P, 0, 1), ", z = ", str(Z, 0, 2), "\n")
  Check(concat(Name, ": z = ", str(Z, 0, 2), " outside 4.5 sigma"), (abs(Z) <= 4.5))
#end

// The paper's 0.6 / 0.4.
#declare S = seed(20250);
#declare C = array[2] {0, 0}
#for (I, 1, N)
  #alternative (rand(S))
    #case (0.6) #declare C[0] = C[0] + 1;
    #case (0.4) #declare C[1] = C[1] + 1;
  #end
#end
Within("0.6/0.4 branch 1", C[0], 0.6)
Within("0.6/0.4 branch 2", C[1], 0.4)
Check_Ran("0.6/0.4: one branch per draw", C[0] + C[1], N)

// The letter soup, with a zero-probability branch in the middle.
#declare S = seed(7);
#declare C = array[4] {0, 0, 0, 0}
#for (I, 1, N)
  #alternative (rand(S))
    #case (0.86) #declare C[0] = C[0] + 1;
    #case (0)    #declare C[3] = C[3] + 1;
    #case (0.08) #declare C[1] = C[1] + 1;
    #case (0.06) #declare C[2] = C[2] + 1;
  #end
#end
Within("soup letter", C[0], 0.86)
Within("soup carrot", C[1], 0.08)
Within("soup parsley", C[2], 0.06)
Check_Ran("soup: zero-probability branch never ran", C[3], 0)

// Ten times 0.1 (the floating sum misses 1): every draw picks a branch.
#declare S = seed(99);
#declare C = array[11] {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}
#for (I, 1, N)
  #alternative (rand(S))
    #case (0.1) #declare C[0] = C[0] + 1;
    #case (0.1) #declare C[1] = C[1] + 1;
    #case (0.1) #declare C[2] = C[2] + 1;
    #case (0.1) #declare C[3] = C[3] + 1;
    #case (0.1) #declare C[4] = C[4] + 1;
    #case (0.1) #declare C[5] = C[5] + 1;
    #case (0.1) #declare C[6] = C[6] + 1;
    #case (0.1) #declare C[7] = C[7] + 1;
    #case (0.1) #declare C[8] = C[8] + 1;
    #case (0.1) #declare C[9] = C[9] + 1;
    #else #declare C[10] = C[10] + 1;
  #end
#end
#for (K, 0, 9)
  Within(concat("tenths branch ", str(K + 1, 0, 0)), C[K], 0.1)
#end
Check_Ran("tenths: #else never ran", C[10], 0)

// A total of 0.5 with #else: #else takes V in (0.5, 1].
#declare S = seed(4242);
#declare C = array[3] {0, 0, 0}
#for (I, 1, N)
  #alternative (rand(S))
    #case (0.2) #declare C[0] = C[0] + 1;
    #case (0.3) #declare C[1] = C[1] + 1;
    #else #declare C[2] = C[2] + 1;
  #end
#end
Within("half branch 1", C[0], 0.2)
Within("half branch 2", C[1], 0.3)
Within("half #else", C[2], 0.5)

Check_Report("alternative-frequencies")
