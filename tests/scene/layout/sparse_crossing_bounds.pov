// on_surface uniform on a union of the primitives whose crossing bound the
// adapter proves (docs/layout.md, "Sparse objects"): a line meets a sphere,
// box, cylinder or cone at most twice (a side and a cap reporting the same
// edge crossing count once), a torus four times, an isosurface max_trace
// times. No line of 30 000 points' tries may exceed them (the warning), and
// every member gets its share of the area, turned, open or closed:
//   sphere r 0.4                         4 pi 0.16                    = 2.01062
//   box 0.5 x 0.6 x 0.7                  2 (0.3 + 0.35 + 0.42)        = 2.14
//   cylinder r 0.25, length 0.8          2 pi 0.2 + 2 pi 0.0625       = 1.64934
//   open cylinder, the same              2 pi 0.2                     = 1.25664
//   cone r 0.3 to 0.1, length 0.6        pi 0.4 sqrt(0.4) + pi 0.1    = 1.10893
//   open cone, the same                  pi 0.4 sqrt(0.4)             = 0.79477
//   torus R 0.5, r 0.15                  4 pi^2 0.075                 = 2.96088
//   isosurface: a sphere r 0.5           pi                           = 3.14159
// expect-exit: 0
// expect-debug: bounds members n=30000 df=7 chi2=\S+ limit=\S+ PASS$
// expect-debug: bounds every point on a member PASS$
// expect-no-warning: more often than its shape allows
#version 3.7;
#include "layout_check.inc"

#declare Body = union {
  sphere { 0, 0.4 }
  box { <-0.25, -0.3, -0.35>, <0.25, 0.3, 0.35> rotate <10, 50, 25> translate 3*x }
  cylinder { <0, -0.4, 0>, <0, 0.4, 0>, 0.25 rotate <40, 0, 30> translate 6*x }
  cylinder { <0, -0.4, 0>, <0, 0.4, 0>, 0.25 open rotate <-20, 60, 0> translate 9*x }
  cone { <0, -0.3, 0>, 0.3, <0, 0.3, 0>, 0.1 rotate <70, 10, 0> translate 3*y }
  cone { <0, -0.3, 0>, 0.3, <0, 0.3, 0>, 0.1 open rotate <0, 0, 80> translate <3, 3, 0> }
  torus { 0.5, 0.15 rotate <45, 20, 0> translate <6, 3, 0> }
  isosurface { function { x*x + y*y + z*z - 0.25 } contained_by { box { -0.6, 0.6 } }
               max_trace 2 accuracy 1e-6 translate <9, 3, 0> }
}
#declare Centres = array[8] { <0, 0, 0>, <3, 0, 0>, <6, 0, 0>, <9, 0, 0>, <0, 3, 0>, <3, 3, 0>, <6, 3, 0>, <9, 3, 0> }
#declare Counts = array[8] { 0, 0, 0, 0, 0, 0, 0, 0 }
#declare Off = 0;
#macro Tally(P)
  #local I = -1;
  #for (K, 0, 7) #if (vlength(P - Centres[K]) < 1) #local I = K; #end #end
  #if (I >= 0) #declare Counts[I] = Counts[I] + 1; #else #declare Off = Off + 1; #end
#end
#layout { on_surface Body uniform count 30000 seed 17 macro Tally }

#declare Shares = array[8] { 2.01062, 2.14, 1.64934, 1.25664, 1.10893, 0.79477, 2.96088, 3.14159 }
Check_Chi2("bounds members", Counts, Shares)
Check("bounds every point on a member", (Off = 0))
