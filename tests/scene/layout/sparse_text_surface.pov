// on_surface uniform on a text: each glyph is sampled as an extrusion, its
// two caps by area and its walls by lines across the extrusion
// (docs/layout.md, "Sparse objects"). The same text clipped by a box that
// cuts nothing is one piece of lines through its box, the old proposal:
// both layouts must give the same distribution over front cap, back cap and
// walls in four bins across the text, by the two-sample chi-square test of
// homogeneity (2 x 12 table, 11 degrees of freedom).
// expect-exit: 0
// expect-debug: text homogeneity n=8000\+8000 df=11 chi2=\S+ limit=\S+ PASS$
// expect-debug: text every point on a part PASS$
#version 3.7;
#include "layout_check.inc"

#declare Depth = 0.25;
#declare Turn = <20, 30, 0>;
#declare Text = text { ttf "timrom.ttf" "Mass" Depth, 0 rotate Turn translate <0.5, 0, 1> }
#declare Clipped = object { Text clipped_by { box { <-10, -10, -10>, <10, 10, 10> } } }
#declare Width = 2.2;  // "Mass" in timrom is about 2 units wide
#declare Bins = 4;
#macro Local(P) vrotate(vrotate(vrotate(P - <0.5, 0, 1>, <0, 0, -Turn.z>), <0, -Turn.y, 0>), <-Turn.x, 0, 0>) #end
// Caps within 1e-3 of their planes: POV-Ray's text transformation and
// vrotate's differ by about 1e-5 across the text. Both layouts are told
// apart by the same rule, which is all the test of homogeneity needs.
#macro Category(P)
  #local L = Local(P);
  #local Part = 2;  // walls
  #if (abs(L.z) < 1e-3) #local Part = 0; #end
  #if (abs(L.z - Depth) < 1e-3) #local Part = 1; #end
  #if (L.z < -1e-3 | L.z > Depth + 1e-3) #declare Off = Off + 1; #end
  (Part * Bins + min(Bins - 1, max(0, floor(L.x / Width * Bins))))
#end
#declare A = array[3 * Bins]
#declare B = array[3 * Bins]
#for (I, 0, 3 * Bins - 1) #declare A[I] = 0; #declare B[I] = 0; #end
#declare Off = 0;
#macro Tally_A(P) #local C = Category(P); #declare A[C] = A[C] + 1; #end
#macro Tally_B(P) #local C = Category(P); #declare B[C] = B[C] + 1; #end
#layout { on_surface Text uniform count 8000 seed 15 macro Tally_A }
#layout { on_surface Clipped uniform count 8000 seed 16 macro Tally_B }

// Pearson's chi-square for a 2 x K table of counts.
#macro Check_Homogeneity(Name, A, B)
  #local K = dimension_size(A, 1);
  #local NA = 0; #local NB = 0; #local Used = 0;
  #for (I, 0, K - 1) #local NA = NA + A[I]; #local NB = NB + B[I]; #end
  #local Chi2 = 0;
  #for (I, 0, K - 1)
    #if (A[I] + B[I] > 0)
      #local Used = Used + 1;
      #local EA = NA * (A[I] + B[I]) / (NA + NB);
      #local EB = NB * (A[I] + B[I]) / (NA + NB);
      #local Chi2 = Chi2 + (A[I] - EA) * (A[I] - EA) / EA + (B[I] - EB) * (B[I] - EB) / EB;
    #end
  #end
  #local Limit = Chi2_Limit(Used - 1);
  #local Ok = false; #if ((Chi2 <= Limit) & (NA > 0) & (NB > 0)) #local Ok = true; #end
  #debug concat(Name, " n=", str(NA, 0, 0), "+", str(NB, 0, 0), " df=", str(Used - 1, 0, 0), " chi2=",
                str(Chi2, 0, 2), " limit=", str(Limit, 0, 2), Verdict(Ok), "\n")
  #for (I, 0, K - 1) #debug concat("- ", Name, "[", str(I, 0, 0), "] ", str(A[I], 0, 0), " ", str(B[I], 0, 0), "\n") #end
#end
Check_Homogeneity("text homogeneity", A, B)
Check("text every point on a part", (Off = 0))
