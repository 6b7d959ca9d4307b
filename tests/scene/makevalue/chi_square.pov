// makevalue() distribution: 100 000 draws (fixed seeds) for several density
// arrays, binned into 40 equal bins over [C - D, C + D]; the expected bin
// probabilities p_k come from the SDL reference CDF (reference_density.inc).
// Pearson's X^2 = sum (n_k - N p_k)^2 / (N p_k) over the bins with p_k > 0
// must stay below the chi-square quantile for p = 0.001 (a correct sampler
// exceeds it with probability 0.001) with df = (bins with p_k > 0) - 1:
//   df 39: 72.055   (quantiles for df 1..39 in Chi2_999 below, from
//   scipy.stats.chi2.ppf(0.999, df)). Bins with p_k = 0 must get no draw.
// Every expected count is at least 5 (the smallest, 6.1, is in the steep
// peak's tail), so the chi-square approximation holds.
// expect-exit: 0
// expect-debug: ^RESULT makevalue-chi-square checks=12 failed=0$
#version 3.7;
global_settings { assumed_gamma 1 }
#include "checks.inc"
#include "reference_density.inc"

#declare Chi2_999 = array[39] {
  10.828, 13.816, 16.266, 18.467, 20.515, 22.458, 24.322, 26.124, 27.877, 29.588,
  31.264, 32.909, 34.528, 36.123, 37.697, 39.252, 40.790, 42.312, 43.820, 45.315,
  46.797, 48.268, 49.728, 51.179, 52.620, 54.052, 55.476, 56.892, 58.301, 59.703,
  61.098, 62.487, 63.870, 65.247, 66.619, 67.985, 69.346, 70.703, 72.055 }

#declare N = 100000;
#declare K = 40;

#macro Chi_Square(Name, A, C, D, Seed)
  Ref_Prepare(A)
  #local Counts = array[K];
  #for (B, 0, K - 1) #local Counts[B] = 0; #end
  #local S = seed(Seed);
  #local Outside = 0;
  #for (I, 1, N)
    #local V = makevalue(A, C, D, S);
    #local B = floor((V - (C - D)) / (2 * D) * K);
    #if (B = K) #local B = K - 1; #end // V = C + D exactly
    #if (B < 0 | B >= K)
      #local Outside = Outside + 1;
    #else
      #local Counts[B] = Counts[B] + 1;
    #end
  #end
  #local X2 = 0;
  #local Bins = 0;
  #local In_Empty = 0;
  #local Min_Expected = N;
  #local F0 = 0;
  #for (B, 0, K - 1)
    #local F1 = Ref_CDF((B + 1) / K);
    #local P = F1 - F0;
    #local F0 = F1;
    #if (P > 1e-12)
      #local X2 = X2 + pow(Counts[B] - N * P, 2) / (N * P);
      #local Bins = Bins + 1;
      #local Min_Expected = min(Min_Expected, N * P);
    #else
      #local In_Empty = In_Empty + Counts[B];
    #end
  #end
  #local Limit = Chi2_999[Bins - 2];
  #debug concat("  ", Name, ": X2 = ", str(X2, 0, 2), ", df = ", str(Bins - 1, 0, 0), ", limit (p = 0.001) = ", str(Limit, 0, 3),
                ", smallest expected count ", str(Min_Expected, 0, 1), "\n")
  Check(concat(Name, ": X2 = ", str(X2, 0, 2), " above ", str(Limit, 0, 3)), (X2 < Limit))
  Check(concat(Name, ": ", str(Outside, 0, 0), " draws outside [C - D, C + D], ", str(In_Empty, 0, 0), " in zero-density bins"), (Outside = 0 & In_Empty = 0))
#end

#declare Gaussian = array[9] {0.0, 0.1, 0.5, 0.9, 1.0, 0.9, 0.5, 0.1, 0.0}
#declare Ramp = array[2] {0, 1}
#declare Constant = array[2] {1.0, 1.0}
#declare Gaps = array[4] {1, 0, 0, 1}  // zero density on the middle third
#declare Steep = array[5] {0, 0.05, 4, 0.05, 0}
// 1001 ordinates with runs of zeros, from a fixed seed.
#declare Q = seed(555);
#declare Rough = array[1001];
#for (I, 0, 1000)
  #declare Rough[I] = (rand(Q) < 0.3 ? 0 : 0.5 + 3 * rand(Q));
#end

Chi_Square("paper gaussian, C = 170, D = 30", Gaussian, 170, 30, 1234)
Chi_Square("ramp {0, 1}", Ramp, 0, 1, 2)
Chi_Square("constant {1, 1}, C = 10, D = 2", Constant, 10, 2, 3)
Chi_Square("{1, 0, 0, 1}", Gaps, 0, 1, 4)
Chi_Square("steep peak {0, 0.05, 4, 0.05, 0}", Steep, -5, 5, 5)
Chi_Square("1001 rough ordinates", Rough, 0.5, 0.5, 6)

Check_Report("makevalue-chi-square")
