// makevalue(A, C, D, S) is F^-1(u) for u = the value rand(S) would have
// returned: two streams with one seed, one feeding makevalue, the other
// rand(), compared against closed-form inverses
//   {1, 1}: C - D + 2 D u
//   {0, 1}: C - D + 2 D sqrt(u)
//   {1, 0}: C - D + 2 D (1 - sqrt(1 - u))
// and, for the paper's gaussian and a density with zero segments, against
// F(makevalue) = u with F integrated in SDL (reference_density.inc).
// Tolerances are floating-point accuracy: 1e-12 relative to |C| + D.
// expect-exit: 0
// expect-debug: ^RESULT makevalue-exact checks=8 failed=0$
#version 3.7;
global_settings { assumed_gamma 1 }
#include "checks.inc"
#include "reference_density.inc"

#declare Draws = 2000;

#macro Closed_Form(Name, A, C, D, Kind, Seed)
  #local S = seed(Seed);
  #local T = seed(Seed);
  #local Worst = 0;
  #for (I, 1, Draws)
    #local V = makevalue(A, C, D, S);
    #local U = rand(T);
    #switch (Kind)
      #case (0) #local W = C - D + 2 * D * U; #break
      #case (1) #local W = C - D + 2 * D * sqrt(U); #break
      #case (2) #local W = C - D + 2 * D * (1 - sqrt(1 - U)); #break
    #end
    #local Worst = max(Worst, abs(V - W) / (abs(C) + D));
  #end
  #debug concat("  ", Name, ": largest relative difference ", Sci(Worst), "\n")
  Check(concat(Name, ": relative difference ", Sci(Worst), " above 1e-12"), (Worst <= 1e-12))
#end

#macro Through_CDF(Name, A, C, D, Seed)
  Ref_Prepare(A)
  #local S = seed(Seed);
  #local T = seed(Seed);
  #local Worst = 0;
  #for (I, 1, Draws)
    #local V = makevalue(A, C, D, S);
    #local U = rand(T);
    #local Worst = max(Worst, abs(Ref_CDF_At(V, C, D) - U));
  #end
  #debug concat("  ", Name, ": largest |F(value) - u| ", Sci(Worst), "\n")
  Check(concat(Name, ": |F(value) - u| = ", Sci(Worst), " above 1e-12"), (Worst <= 1e-12))
#end

Closed_Form("constant {1, 1}", array[2] {1, 1}, -1, 0.5, 0, 11)
Closed_Form("constant {3, 3, 3} on [10, 50]", array[3] {3, 3, 3}, 30, 20, 0, 12)
Closed_Form("ramp {0, 1}", array[2] {0, 1}, 3, 2, 1, 13)
Closed_Form("ramp {0, 0.5, 1} (same density)", array[3] {0, 0.5, 1}, 3, 2, 1, 14)
Closed_Form("ramp {1, 0}", array[2] {1, 0}, 0, 1, 2, 15)
Closed_Form("unnormalised ramp {0, 250}", array[2] {0, 250}, 100, 7, 1, 16)
Through_CDF("paper gaussian", array[9] {0.0, 0.1, 0.5, 0.9, 1.0, 0.9, 0.5, 0.1, 0.0}, 170, 30, 1234)
Through_CDF("zero segments {0, 0, 2, 1, 0, 0, 3}", array[7] {0, 0, 2, 1, 0, 0, 3}, 0, 1, 99)

Check_Report("makevalue-exact")
