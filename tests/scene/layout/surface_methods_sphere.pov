// #layout on_surface on a sphere, with each method (uniform, chord, probe):
// every point on the sphere, normal = (P - C)/R, and uniform over the area:
// z uniform in [-R, R] (Archimedes) and the azimuth uniform, in 10 bins each.
// expect-exit: 0
// expect-debug: uniform z n=6000 df=9 chi2=\S+ limit=\S+ PASS$
// expect-debug: uniform azimuth n=6000 df=9 chi2=\S+ limit=\S+ PASS$
// expect-debug: uniform on sphere max/limit=\S+ PASS$
// expect-debug: uniform normal max/limit=\S+ PASS$
// expect-debug: chord z n=6000 df=9 chi2=\S+ limit=\S+ PASS$
// expect-debug: chord azimuth n=6000 df=9 chi2=\S+ limit=\S+ PASS$
// expect-debug: chord on sphere max/limit=\S+ PASS$
// expect-debug: chord normal max/limit=\S+ PASS$
// expect-debug: probe z n=6000 df=9 chi2=\S+ limit=\S+ PASS$
// expect-debug: probe azimuth n=6000 df=9 chi2=\S+ limit=\S+ PASS$
// expect-debug: probe on sphere max/limit=\S+ PASS$
// expect-debug: probe normal max/limit=\S+ PASS$
#version 3.7;
#include "layout_check.inc"

#declare C = <0.3, -0.2, 0.1>;
#declare R = 0.8;
#declare Ball = sphere { C, R }
#declare N = 6000;

#macro Reset()
  #declare ZCounts = array[10];
  #declare ACounts = array[10];
  #for (I, 0, 9) #declare ZCounts[I] = 0; #declare ACounts[I] = 0; #end
  #declare RadiusErr = 0;
  #declare NormalErr = 0;
#end
#macro Tally(P, Nrm)
  #local D = (P - C)/R;
  #declare ZCounts[min(9, floor((D.z + 1)*5))] = ZCounts[min(9, floor((D.z + 1)*5))] + 1;
  #local A = (atan2(D.y, D.x) + pi)/(2*pi);
  #declare ACounts[min(9, floor(A*10))] = ACounts[min(9, floor(A*10))] + 1;
  #declare RadiusErr = max(RadiusErr, abs(vlength(P - C) - R));
  #declare NormalErr = max(NormalErr, vlength(Nrm - D));
#end
#macro Report(Name)
  #local Shares = array[10] { 1, 1, 1, 1, 1, 1, 1, 1, 1, 1 }
  Check_Chi2(concat(Name, " z"), ZCounts, Shares)
  Check_Chi2(concat(Name, " azimuth"), ACounts, Shares)
  Check_Max(concat(Name, " on sphere"), RadiusErr, 1e-6)
  Check_Max(concat(Name, " normal"), NormalErr, 1e-6)
#end

Reset()
#layout { on_surface Ball uniform count N seed 1 macro Tally }
Report("uniform")
Reset()
#layout { on_surface Ball chord count N seed 2 macro Tally }
Report("chord")
Reset()
#layout { on_surface Ball probe count N seed 3 macro Tally }
Report("probe")
