// #layout along a POV-Ray natural_spline (a near circle of 12 keys) and a
// cubic_spline: the row's points are at equal arc length. The arc length is
// measured here independently, by a polyline of 24 000 chords through the
// spline (its error, of the order of L (h kappa)^2 / 24 with h = L / 24 000,
// is far below the 1e-5 L allowed here); each row point is located on it by
// projection onto the chords next to its nearest sample. POV-Ray's
// cubic_spline stands still before its second key and after its second-last
// one: the row's ends fall there, and the tangent there is the way it moves.
// The tangent (Normal) is checked against the polyline's direction there.
// expect-debug: natural ring at equal arc length max/limit=\S+ PASS$
// expect-debug: natural ring tangents max/limit=\S+ PASS$
// expect-debug: cubic row at equal arc length max/limit=\S+ PASS$
// expect-debug: cubic row tangents max/limit=\S+ PASS$
#version 3.7;
#include "layout_check.inc"

#macro Check_Row(Name, S, T0, T1, N, Closed, Points, Tangents)
  #local M = 24000;
  #local Cum = array[M + 1];
  #local Cum[0] = 0;
  #local Prev = S(T0);
  #for (I, 1, M)
    #local Q = S(T0 + (T1 - T0)*I/M);
    #local Cum[I] = Cum[I - 1] + vlength(Q - Prev);
    #local Prev = Q;
  #end
  #local L = Cum[M];
  #local Worst = 0;
  #local Worst_Tangent = 0;
  #for (K, 0, N - 1)
    // the sample nearest to the row point, searched around its expected place
    #local Want = (Closed ? K*L/N : K*L/(N - 1));
    #local J = 0;
    #while (J < M & Cum[J] < Want) #local J = J + 1; #end
    #local Best = J; #local Best_D = 1e9;
    #for (I, max(0, J - 50), min(M, J + 50))
      #local D = vlength(S(T0 + (T1 - T0)*I/M) - Points[K]);
      #if (D < Best_D) #local Best_D = D; #local Best = I; #end
    #end
    // the point's arc position: projected onto the chords on either side of the sample
    #local Pos = Cum[Best]; #local Off = Best_D;
    #for (I, max(0, Best - 1), min(M - 1, Best))
      #local Qa = S(T0 + (T1 - T0)*I/M); #local Qb = S(T0 + (T1 - T0)*(I + 1)/M);
      #local Len = vlength(Qb - Qa);
      #if (Len > 0)
        #local U = min(1, max(0, vdot(Points[K] - Qa, Qb - Qa)/(Len*Len)));
        #local D = vlength(Qa + U*(Qb - Qa) - Points[K]);
        #if (D <= Off) #local Off = D; #local Pos = Cum[I] + U*Len; #end
      #end
    #end
    #local Worst = max(Worst, abs(Pos - Want) + Off);
    // the polyline's direction there: between the nearest samples on either
    // side that lie elsewhere (the spline may stand still around an end)
    #local Here = S(T0 + (T1 - T0)*Best/M);
    #local A = Best; #local B = Best;
    #while (A > 0 & vlength(S(T0 + (T1 - T0)*A/M) - Here) = 0) #local A = A - 1; #end
    #while (B < M & vlength(S(T0 + (T1 - T0)*B/M) - Here) = 0) #local B = B + 1; #end
    #if (Best > 0 & Best < M & A < Best & B > Best)
      #local A = max(A, Best - 1); #local B = min(B, Best + 1);
    #end
    #local Dir = vnormalize(S(T0 + (T1 - T0)*B/M) - S(T0 + (T1 - T0)*A/M));
    #local Worst_Tangent = max(Worst_Tangent, vlength(Dir - Tangents[K]));
  #end
  Check_Max(concat(Name, " at equal arc length"), Worst, 1e-5*L)
  Check_Max(concat(Name, " tangents"), Worst_Tangent, 1e-3)
#end

#declare Ring = spline { natural_spline
  #for (I, 0, 12) I, <1.5*cos(2*pi*I/12), 0.2*sin(4*pi*I/12), 1.5*sin(2*pi*I/12)> #end }
#declare P = array[9];
#declare Tn = array[9];
#macro Keep(Point, Normal, Colour, Index) #declare P[Index] = Point; #declare Tn[Index] = Normal; #end
#layout { along Ring count 9 closed macro Keep }
Check_Row("natural ring", Ring, 0, 12, 9, true, P, Tn)

#declare Wave = spline { cubic_spline -1, <-1, 0, 0> 0, <0, 0, 0> 1, <1, 1, 0> 2, <2, 0, 1> 3, <3, 0.5, 1> 4, <4, 0, 0> }
#layout { along Wave count 7 macro Keep }
Check_Row("cubic row", Wave, -1, 4, 7, false, P, Tn)
