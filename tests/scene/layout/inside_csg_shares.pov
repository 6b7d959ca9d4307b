// #layout inside a CSG object: points land in each part in proportion to
// its volume and uniformly over equal-volume cells.
// Object: a sphere (r 1, two half-balls of 2.0944 each) and, apart from it,
// a 2x2x2 box with a 1x1x2 quarter cut away by difference (six unit cells).
// expect-exit: 0
// expect-debug: ^#layout at line \d+: inside placed 20000 of 20000 points in \d+ tries
// expect-debug: inside cells n=20000 df=7 chi2=\S+ limit=\S+ PASS$
// expect-debug: inside no point in the cut-away part PASS$
// expect-debug: inside points within the ball PASS$
#version 3.7;
#include "layout_check.inc"

#declare Obj = union {
  sphere { 0, 1 }
  difference {
    box { <2, -1, -1>, <4, 1, 1> }
    box { <3, 0, -2>, <5, 2, 2> }
  }
}
#declare Counts = array[8] { 0, 0, 0, 0, 0, 0, 0, 0 }
#declare Cut = 0;
#declare OutOfBall = 0;
#macro Tally(P)
  #if (P.x < 1.5)
    #if (vlength(P) > 1 + 1e-9) #declare OutOfBall = OutOfBall + 1; #end
    #declare C = (P.x < 0 ? 0 : 1);
  #else
    #declare I = floor(P.x - 2);
    #declare J = floor(P.y + 1);
    #declare K = floor(P.z + 1);
    #if (I = 0)
      #declare C = 2 + 2*J + K;
    #else
      #if (J != 0) #declare Cut = Cut + 1; #end
      #declare C = 6 + K;
    #end
  #end
  #declare Counts[C] = Counts[C] + 1;
#end
#layout { inside Obj count 20000 seed 11 macro Tally }

#declare Half = 2*pi/3;
#declare Shares = array[8] { Half, Half, 1, 1, 1, 1, 1, 1 }
Check_Chi2("inside cells", Counts, Shares)
Check("inside no point in the cut-away part", (Cut = 0))
Check("inside points within the ball", (OutOfBall = 0))
