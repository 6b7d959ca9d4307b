// on_surface uniform on a sparse union: members far apart in a large box,
// each of another kind (a sphere, a turned box, a slanted cylinder and cone,
// a tilted torus, a mesh of two triangles), so the layout proposes lines
// member by member (docs/layout.md, "Sparse objects"): every member still
// gets exactly its share of the area.
//   sphere r 0.3                       4 pi 0.09            = 1.13097
//   box 0.4 x 0.6 x 0.8                2 (0.24 + 0.32 + 0.48) = 2.08
//   cylinder r 0.2, length 1           2 pi 0.2 + 2 pi 0.04 = 1.50796
//   cone r 0.3 to 0.1, length 0.8      pi 0.4 sqrt(0.68) + pi 0.1 = 1.35038
//   torus R 0.5, r 0.1                 4 pi^2 0.05          = 1.97392
//   mesh: a square of side 0.5         0.25
// expect-exit: 0
// expect-debug: sparse members n=12000 df=5 chi2=\S+ limit=\S+ PASS$
// expect-debug: sparse every point on a member PASS$
// expect-no-warning: more often than its shape allows
#version 3.7;
#include "layout_check.inc"

#declare Body = union {
  sphere { <0, 0, 0>, 0.3 }
  box { <-0.2, -0.3, -0.4>, <0.2, 0.3, 0.4> rotate <30, 40, 10> translate <6, 0, 0> }
  cylinder { <-0.5, 0, 0>, <0.5, 0, 0>, 0.2 rotate <0, 30, 50> translate <0, 6, 0> }
  cone { <0, -0.4, 0>, 0.3, <0, 0.4, 0>, 0.1 rotate <20, 0, 35> translate <6, 6, 0> }
  torus { 0.5, 0.1 rotate <60, 0, 20> translate <0, 0, 6> }
  mesh { triangle { <0, 0, 0>, <0.5, 0, 0>, <0.5, 0.5, 0> } triangle { <0, 0, 0>, <0.5, 0.5, 0>, <0, 0.5, 0> }
         rotate 30*y translate <6, 0, 6> }
}
#declare Centres = array[6] { <0, 0, 0>, <6, 0, 0>, <0, 6, 0>, <6, 6, 0>, <0, 0, 6>, <6, 0, 6> }
#declare Counts = array[6] { 0, 0, 0, 0, 0, 0 }
#declare Off = 0;
#macro Tally(P)
  #local I = -1;
  #for (K, 0, 5) #if (vlength(P - Centres[K]) < 1) #local I = K; #end #end
  #if (I = 0) #if (abs(vlength(P) - 0.3) > 1e-6) #local I = -1; #end #end
  #if (I >= 0) #declare Counts[I] = Counts[I] + 1; #else #declare Off = Off + 1; #end
#end
#layout { on_surface Body uniform count 12000 seed 12 macro Tally }

#declare Shares = array[6] { 1.13097, 2.08, 1.50796, 1.35038, 1.97392, 0.25 }
Check_Chi2("sparse members", Counts, Shares)
Check("sparse every point on a member", (Off = 0))
