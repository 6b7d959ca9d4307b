// An SDL reference for makevalue() tests, independent of the C++ sampler:
// the cumulative distribution of a piecewise-linear density given by the
// ordinates of a 1-D float array, by direct integration (prefix masses of
// trapezoids, then the partial trapezoid in the segment).
//   Ref_Prepare(A)  snapshot A's ordinates and prefix masses
//   Ref_CDF(T)      F at T in [0, 1], the unit interval of the abscissae
//   Ref_CDF_At(X, C, D)  F at X in [C - D, C + D]
#ifndef (Reference_Density_Inc_Temp)
#declare Reference_Density_Inc_Temp = 1;

#macro Ref_Prepare(A)
  #declare Ref_N = dimension_size(A, 1);
  #declare Ref_Y = array[Ref_N];
  #declare Ref_M = array[Ref_N];
  #declare Ref_M[0] = 0;
  #for (Ref_I, 0, Ref_N - 1)
    #declare Ref_Y[Ref_I] = A[Ref_I];
  #end
  #for (Ref_I, 0, Ref_N - 2)
    #declare Ref_M[Ref_I + 1] = Ref_M[Ref_I] + (A[Ref_I] + A[Ref_I + 1]) / 2;
  #end
#end

#macro Ref_CDF(T)
  #local Ref_S = min(max(T, 0), 1) * (Ref_N - 1);
  #local Ref_K = min(floor(Ref_S), Ref_N - 2);
  #local Ref_X = Ref_S - Ref_K;
  #local Ref_A = Ref_Y[Ref_K];
  #local Ref_B = Ref_Y[Ref_K + 1];
  ((Ref_M[Ref_K] + Ref_A * Ref_X + (Ref_B - Ref_A) * Ref_X * Ref_X / 2) / Ref_M[Ref_N - 1])
#end

#macro Ref_CDF_At(X, C, D)
  Ref_CDF((X - (C - D)) / (2 * D))
#end

#end
