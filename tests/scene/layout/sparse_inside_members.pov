// inside a sparse union: members far apart in a large box (a sphere, a turned
// box, a cylinder, a half ball cut by a box, two overlapping spheres), so
// the layout draws from the members' boxes (docs/layout.md, "Sparse
// objects"), each point kept with chance 1/m where m boxes hold it: every
// member still gets exactly its share of the volume, the overlapping pair
// its union's.
//   sphere r 0.3                   4/3 pi 0.027                    = 0.113097
//   box 0.4 x 0.6 x 0.8                                            = 0.192
//   cylinder r 0.2, length 1       pi 0.04                         = 0.125664
//   half ball r 0.4                2/3 pi 0.064                    = 0.134041
//   two balls r 0.3, 0.3 apart     2 (0.113097) - pi 1.5 0.09 / 12 = 0.190851
// expect-exit: 0
// expect-debug: sparse inside n=12000 df=4 chi2=\S+ limit=\S+ PASS$
// expect-debug: sparse inside every point in a member PASS$
#version 3.7;
#include "layout_check.inc"

#declare Body = union {
  sphere { <0, 0, 0>, 0.3 }
  box { <-0.2, -0.3, -0.4>, <0.2, 0.3, 0.4> rotate <30, 40, 10> translate <6, 0, 0> }
  cylinder { <-0.5, 0, 0>, <0.5, 0, 0>, 0.2 rotate <0, 30, 50> translate <0, 6, 0> }
  intersection { sphere { 0, 0.4 } box { <-1, -1, -1>, <1, 0, 1> } translate <6, 6, 0> }
  union { sphere { <-0.15, 0, 0>, 0.3 } sphere { <0.15, 0, 0>, 0.3 } translate <0, 0, 6> }
}
#declare Centres = array[5] { <0, 0, 0>, <6, 0, 0>, <0, 6, 0>, <6, 6, 0>, <0, 0, 6> }
#declare Counts = array[5] { 0, 0, 0, 0, 0 }
#declare Off = 0;
#macro Tally(P)
  #local I = -1;
  #for (K, 0, 4) #if (vlength(P - Centres[K]) < 1) #local I = K; #end #end
  #if (I >= 0) #declare Counts[I] = Counts[I] + 1; #else #declare Off = Off + 1; #end
#end
#layout { inside Body count 12000 seed 13 macro Tally }

#declare Shares = array[5] { 0.113097, 0.192, 0.125664, 0.134041, 0.190851 }
Check_Chi2("sparse inside", Counts, Shares)
Check("sparse inside every point in a member", (Off = 0))
