// #layout rate R: over 100 seeds the mean number of points is R times the
// analytic measure (volume inside, area seen from above on_top: the cup's
// rim and floor seen from above make its whole disc; surface area on_surface
// uniform), within 4.5 standard errors of a Poisson mean:
// |mean - mu| <= 4.5 sqrt(mu / 100).
// expect-debug: rate box inside .* PASS$
// expect-debug: rate sphere inside .* PASS$
// expect-debug: rate sphere on_top .* PASS$
// expect-debug: rate box on_top .* PASS$
// expect-debug: rate torus inside .* PASS$
// expect-debug: rate torus on_top .* PASS$
// expect-debug: rate cup on_top .* PASS$
// expect-debug: rate torus on_surface .* PASS$
// expect-debug: rate cup on_surface .* PASS$
// expect-debug: rate box on_surface .* PASS$
// expect-no-debug: FAIL
#version 3.7;
#include "layout_check.inc"

#declare Seeds = 100;
#declare N = 0;
#macro Count() #declare N = N + 1; #end
#macro Check_Rate(Name, Mu, Mean)
  #local Limit = 4.5*sqrt(Mu/Seeds);
  #debug concat(Name, " mean=", str(Mean, 0, 2), " mu=", str(Mu, 0, 2), " limit=", str(Limit, 0, 2),
                Verdict((abs(Mean - Mu) <= Limit)), "\n")
#end

#declare Box = box { <0, 0, 0>, <2, 1, 3> }
#declare Ball = sphere { <1, 2, 3>, 1.5 }
#declare TR = 1; #declare Tr = 0.3;
#declare Torus = torus { TR, Tr }
// An open cup: wall between radii Ri and Ro up to H, on a base of B.
#declare Ri = 0.6; #declare Ro = 1; #declare H = 1; #declare B = 0.2;
#declare Cup = difference { cylinder { 0, H*y, Ro } cylinder { B*y, (H + 1)*y, Ri } }
#declare CupArea = 2*pi*Ro*H + 2*pi*Ri*(H - B) + pi*(Ro*Ro - Ri*Ri) + pi*Ro*Ro + pi*Ri*Ri;

#declare N = 0; #for (S, 1, Seeds) #layout { inside Box rate 8 seed S macro Count } #end
Check_Rate("rate box inside", 8*6, N/Seeds)
#declare N = 0; #for (S, 1, Seeds) #layout { inside Ball rate 4 seed S macro Count } #end
Check_Rate("rate sphere inside", 4*4/3*pi*pow(1.5, 3), N/Seeds)
#declare N = 0; #for (S, 1, Seeds) #layout { on_top Ball rate 8 seed S macro Count } #end
Check_Rate("rate sphere on_top", 8*pi*1.5*1.5, N/Seeds)
#declare N = 0; #for (S, 1, Seeds) #layout { on_top Box rate 8 seed S macro Count } #end
Check_Rate("rate box on_top", 8*6, N/Seeds)
#declare N = 0; #for (S, 1, Seeds) #layout { inside Torus rate 20 seed S macro Count } #end
Check_Rate("rate torus inside", 20*2*pi*pi*TR*Tr*Tr, N/Seeds)
#declare N = 0; #for (S, 1, Seeds) #layout { on_top Torus rate 8 seed S macro Count } #end
Check_Rate("rate torus on_top", 8*4*pi*TR*Tr, N/Seeds)
#declare N = 0; #for (S, 1, Seeds) #layout { on_top Cup rate 8 seed S macro Count } #end
Check_Rate("rate cup on_top", 8*pi*Ro*Ro, N/Seeds)
#declare N = 0; #for (S, 1, Seeds) #layout { on_surface Torus rate 6 seed S macro Count } #end
Check_Rate("rate torus on_surface", 6*4*pi*pi*TR*Tr, N/Seeds)
#declare N = 0; #for (S, 1, Seeds) #layout { on_surface Cup uniform rate 6 seed S macro Count } #end
Check_Rate("rate cup on_surface", 6*CupArea, N/Seeds)
#declare N = 0; #for (S, 1, Seeds) #layout { on_surface Box rate 2 seed S macro Count } #end
Check_Rate("rate box on_surface", 2*2*(2 + 6 + 3), N/Seeds)
