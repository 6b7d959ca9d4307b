// #layout grid: the candidates are the lattice points from the bounding
// box's minimum corner plus half a spacing, in lattice order (x fastest,
// then z, then y); inside keeps those inside the sphere, on_top traces each
// point of the top face's lattice down onto the plane. Compared point by
// point with the lattice computed here. count N keeps the first N.
// expect-debug: #layout at line 20: inside grid placed \d+ points
// expect-debug: grid inside sphere exact PASS$
// expect-debug: grid on_top plane exact PASS$
// expect-debug: grid count keeps the first PASS$
#version 3.7;
#include "layout_check.inc"

#declare Ball = sphere { <0.1, 0, 0>, 1 }
#declare S = <0.3, 0.25, 0.4>;
#declare Lo = min_extent(Ball);
#declare Hi = max_extent(Ball);
#declare Got = array[1000];
#declare N = 0;
#macro Keep(P) #declare Got[N] = P; #declare N = N + 1; #end
#layout { inside Ball grid S macro Keep }
#declare Nx = ceil((Hi.x - Lo.x)/S.x - 1e-9); #declare Ny = ceil((Hi.y - Lo.y)/S.y - 1e-9);
#declare Nz = ceil((Hi.z - Lo.z)/S.z - 1e-9);
#declare K = 0;
#declare Ok = true;
#for (J, 0, Ny - 1) #for (Kz, 0, Nz - 1) #for (I, 0, Nx - 1)
  #local Q = Lo + <I + 0.5, J + 0.5, Kz + 0.5>*S;
  #if (inside(Ball, Q))
    #if (K >= N) #declare Ok = false; #elseif (vlength(Got[K] - Q) > 1e-12) #declare Ok = false; #end
    #declare K = K + 1;
  #end
#end #end #end
Check("grid inside sphere exact", (Ok & (K = N) & (N > 100)))

#declare Plane = box { <0, -0.5, 0>, <2, 0, 1> }
#declare N = 0;
#layout { on_top Plane grid 0.5 macro Keep }
#declare Ok = (N = 8);
#for (K, 0, 7)
  #if (vlength(Got[K] - <0.25 + 0.5*mod(K, 4), 0, 0.25 + 0.5*floor(K/4)>) > 1e-12) #declare Ok = false; #end
#end
Check("grid on_top plane exact", Ok)
#declare N = 0;
#layout { on_top Plane grid 0.5 count 3 macro Keep }
Check("grid count keeps the first", ((N = 3) & (vlength(Got[2] - <1.25, 0, 0.25>) < 1e-12)))
