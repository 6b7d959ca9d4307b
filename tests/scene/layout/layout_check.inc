// Checks for the #layout scene tests, computed in SDL. Each check prints
// one line "NAME ... PASS" or "NAME ... FAIL"; a test's expectations require
// the PASS lines, so a failed check fails the test.
//
// Statistical thresholds come from the math, never from the data:
// - chi-square: the upper p = 1e-6 quantile of chi-square with DF degrees of
//   freedom, by the Wilson-Hilferty approximation
//       q = DF * (1 - 2/(9 DF) + z sqrt(2/(9 DF)))^3,  z = 4.753424
//   (z: the standard normal's upper 1e-6 quantile);
// - a single share: |k - N p| <= 4.5 sqrt(N p (1 - p)) (4.5 sigma, two-sided
//   p ~ 7e-6 under the normal approximation).
// Every test uses a fixed seed, so it passes or fails the same way each run.
#ifndef (Layout_Check_Inc_Temp)
#declare Layout_Check_Inc_Temp = version;
#version 3.7;

global_settings { assumed_gamma 1 }

#declare Layout_Check_Z = 4.753424;

#macro Verdict(Cond)
  #if (Cond) " PASS" #else " FAIL" #end
#end

#macro Chi2_Limit(DF)
  #local A = 2/(9*DF);
  (DF*pow(1 - A + Layout_Check_Z*sqrt(A), 3))
#end

// Counts: array of observed counts; Shares: array of expected shares (sum 1).
#macro Check_Chi2(Name, Counts, Shares)
  #local K = dimension_size(Counts, 1);
  #local Total = 0;
  #local ShareSum = 0;
  #for (I, 0, K-1)
    #local Total = Total + Counts[I];
    #local ShareSum = ShareSum + Shares[I];
  #end
  #local Chi2 = 0;
  #for (I, 0, K-1)
    #local E = Total*Shares[I]/ShareSum;
    #local Chi2 = Chi2 + (Counts[I] - E)*(Counts[I] - E)/E;
  #end
  #local Limit = Chi2_Limit(K - 1);
  #local Ok = false; #if ((Total > 0) & (Chi2 <= Limit)) #local Ok = true; #end
  #debug concat(Name, " n=", str(Total, 0, 0), " df=", str(K-1, 0, 0), " chi2=", str(Chi2, 0, 2),
                " limit=", str(Limit, 0, 2), Verdict(Ok), "\n")
  #for (I, 0, K-1)
    #debug concat("- ", Name, "[", str(I, 0, 0), "] observed=", str(Counts[I], 0, 0),
                  " expected=", str(Total*Shares[I]/ShareSum, 0, 1), "\n")
  #end
#end

// K of N in a category of expected share P: 4.5 sigma. Prints the
// deviation in sigmas (keep names short: povray wraps lines at 80 columns).
#macro Check_Share(Name, K, N, P)
  #local Sigma = sqrt(N*P*(1 - P));
  #local Dev = abs(K - N*P);
  #local Ok = false; #if ((N > 0) & (Dev <= 4.5*Sigma)) #local Ok = true; #end
  #debug concat(Name, " k=", str(K, 0, 0), " n=", str(N, 0, 0), " E=", str(N*P, 0, 1),
                " z=", str(Dev/max(Sigma, 1e-300), 0, 2), Verdict(Ok), "\n")
#end

// A condition that must hold.
#macro Check(Name, Cond)
  #debug concat(Name, Verdict(Cond), "\n")
#end

// Value <= Limit; prints Value/Limit.
#macro Check_Max(Name, Value, Limit)
  #local Ok = false; #if ((Value <= Limit)) #local Ok = true; #end
  #debug concat(Name, " max/limit=", str(Value/Limit, 0, 4), Verdict(Ok), "\n")
#end

// A checksum of an array of vectors, sensitive to order and to every digit
// that str(..., 0, 9) shows.
#macro Points_Checksum(A)
  #local S = 0;
  #for (I, 0, dimension_size(A, 1) - 1)
    #local S = S + (I + 1)*(A[I].x + 3*A[I].y + 7*A[I].z) + 0.5*sin(1000*A[I].x + 2000*A[I].y + 3000*A[I].z);
  #end
  S
#end

#version Layout_Check_Inc_Temp;
#end
