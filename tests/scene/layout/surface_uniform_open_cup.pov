// #layout on_surface uniform on an open cup, difference { cylinder
// cylinder } open at the top: every part of its surface gets its share of
// the area, the inner wall and the floor inside included.
//   outer wall  2 pi 1 2      = 4 pi
//   bottom      pi 1^2        = 1 pi
//   rim         pi (1 - 0.64) = 0.36 pi
//   inner wall  2 pi 0.8 1.8  = 2.88 pi
//   inner floor pi 0.8^2      = 0.64 pi
// expect-exit: 0
// expect-debug: cup parts n=16000 df=4 chi2=\S+ limit=\S+ PASS$
// expect-debug: cup inner wall k=\d+ n=16000 .* PASS$
// expect-debug: cup every point on a part PASS$
#version 3.7;
#include "layout_check.inc"

#declare Cup = difference {
  cylinder { <0, 0, 0>, <0, 2, 0>, 1 }
  cylinder { <0, 0.2, 0>, <0, 2.5, 0>, 0.8 }
}
#declare Counts = array[5] { 0, 0, 0, 0, 0 }
#declare Off = 0;
#macro Part(P)
  #local E = 1e-6;
  #local Rho = vlength(<P.x, 0, P.z>);
  #local I = -1;
  #if (abs(Rho - 1) < E & P.y > -E & P.y < 2 + E)  #local I = 0;
  #elseif (abs(P.y) < E & Rho < 1 + E)             #local I = 1;
  #elseif (abs(P.y - 2) < E & Rho > 0.8 - E)       #local I = 2;
  #elseif (abs(Rho - 0.8) < E & P.y > 0.2 - E)     #local I = 3;
  #elseif (abs(P.y - 0.2) < E & Rho < 0.8 + E)     #local I = 4;
  #end
  #if (I >= 0) #declare Counts[I] = Counts[I] + 1; #else #declare Off = Off + 1; #end
#end
#layout { on_surface Cup uniform count 16000 seed 21 macro Part }

#declare Shares = array[5] { 4, 1, 0.36, 2.88, 0.64 }
Check_Chi2("cup parts", Counts, Shares)
Check_Share("cup inner wall", Counts[3], 16000, 2.88/8.88)
Check("cup every point on a part", (Off = 0))
