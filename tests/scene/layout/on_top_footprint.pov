// #layout on_top: points uniform over the footprint seen from above, each
// the topmost surface point (trace() from above finds the same point), with
// the outward normal of the surface there.
// Object: a slab (top y = 0) over [-1,1]^2, a ball of radius 0.5 at the
// origin sticking out of it, and a plank at y = 0.7 above x in [0.4, 1]
// that hides the slab under it.
// expect-exit: 0
// expect-debug: on_top footprint n=8000 df=15 chi2=\S+ limit=\S+ PASS$
// expect-debug: on_top ball share k=\d+ n=8000 .* PASS$
// expect-debug: on_top topmost \(trace from above\) max/limit=\S+ PASS$
// expect-debug: on_top normals max/limit=\S+ PASS$
// expect-debug: on_top nothing under the plank PASS$
#version 3.7;
#include "layout_check.inc"

#declare C = <0, 0, 0>;
#declare R = 0.5;
#declare Obj = union {
  box { <-1, -0.5, -1>, <1, 0, 1> }
  sphere { C, R }
  box { <0.4, 0.6, -1>, <1, 0.7, 1> }
}
#declare Counts = array[16];
#for (I, 0, 15) #declare Counts[I] = 0; #end
#declare Ball = 0;
#declare Under = 0;
#declare TraceErr = 0;
#declare NormalErr = 0;
#macro Probe(P, N)
  #declare Counts[min(3, floor((P.x + 1)*2)) + 4*min(3, floor((P.z + 1)*2))] =
    Counts[min(3, floor((P.x + 1)*2)) + 4*min(3, floor((P.z + 1)*2))] + 1;
  #local TN = <0, 0, 0>;
  #local H = trace(Obj, <P.x, 5, P.z>, -y, TN);
  #declare TraceErr = max(TraceErr, vlength(H - P));
  #if (P.x >= 0.4)
    #if (abs(P.y - 0.7) > 1e-9) #declare Under = Under + 1; #end
    #local Expected = y;
  #else
    #if (P.y > 1e-6)
      #declare Ball = Ball + 1;
      #local Expected = (P - C)/R;
    #else
      #local Expected = y;
    #end
  #end
  #declare NormalErr = max(NormalErr, vlength(N - Expected));
#end
#layout { on_top Obj count 8000 seed 5 macro Probe }

#declare Shares = array[16];
#for (I, 0, 15) #declare Shares[I] = 1; #end
Check_Chi2("on_top footprint", Counts, Shares)
// The ball pokes out where x < 0.4 everywhere (its radius is 0.5, the plank
// starts at x = 0.4): its visible footprint is the disc minus the segment
// x >= 0.4, area R^2 (pi - acos(0.8) + 0.8 * 0.6).
#declare BallArea = R*R*(pi - acos(0.4/R) + (0.4/R)*sqrt(1 - 0.64));
Check_Share("on_top ball share", Ball, 8000, BallArea/4)
Check_Max("on_top topmost (trace from above)", TraceErr, 1e-6)
Check_Max("on_top normals", NormalErr, 1e-6)
Check("on_top nothing under the plank", (Under = 0))
