// #layout on_surface uniform on a torus (R 1, r 0.25) and, apart, a sphere
// (r 0.5): each part in proportion to its area, and the torus's outer and
// inner halves (further from / nearer to its axis than R) in proportion to
// theirs: 2 pi r (pi R +- 2 r). A method biased toward what is seen from
// outside (chord) gives the inner half too little.
// expect-exit: 0
// expect-debug: torus parts n=16000 df=3 chi2=\S+ limit=\S+ PASS$
// expect-debug: torus share k=\d+ n=16000 .* PASS$
// expect-debug: torus every point on a part PASS$
#version 3.7;
#include "layout_check.inc"

#declare TR = 1;
#declare Tr = 0.25;
#declare SC = <0, 2, 0>;
#declare SR = 0.5;
#declare Counts = array[4] { 0, 0, 0, 0 }
#declare Off = 0;
// On the torus within 1e-5: POV-Ray's torus hits (a quartic's roots) are
// off by up to 4e-6 on grazing lines, whichever proposal draws the lines.
#macro Part(P)
  #local Rho = vlength(<P.x, 0, P.z>);
  #if (abs(vlength(P - SC) - SR) < 1e-6)
    #local I = (P.y > SC.y ? 2 : 3);
  #elseif (abs(vlength(<Rho - TR, P.y, 0>) - Tr) < 1e-5)
    #local I = (Rho > TR ? 0 : 1);
  #else
    #declare Off = Off + 1;
    #local I = -1;
  #end
  #if (I >= 0) #declare Counts[I] = Counts[I] + 1; #end
#end
#layout {
  on_surface union { torus { TR, Tr } sphere { SC, SR } } uniform
  count 16000 seed 8 macro Part
}

#declare Shares = array[4] {
  2*pi*Tr*(pi*TR + 2*Tr), 2*pi*Tr*(pi*TR - 2*Tr), 2*pi*SR*SR, 2*pi*SR*SR
}
Check_Chi2("torus parts", Counts, Shares)
#declare TorusArea = 4*pi*pi*TR*Tr;
Check_Share("torus share", Counts[0] + Counts[1], 16000, TorusArea/(TorusArea + 4*pi*SR*SR))
Check("torus every point on a part", (Off = 0))
