// #layout seed and stream: the same seed gives the same points, another
// seed other points; `stream RS` draws from an existing stream (a fresh
// seed(7) gives what `seed 7` gives) and advances it; without either, a
// fixed default seed.
// expect-exit: 0
// expect-debug: same seed same points PASS$
// expect-debug: other seed other points PASS$
// expect-debug: stream seed\(7\) = seed 7 PASS$
// expect-debug: stream advanced PASS$
// expect-debug: stream continues PASS$
// expect-debug: default seed fixed PASS$
#version 3.7;
#include "layout_check.inc"

#declare Obj = sphere { 0, 1 }
#macro Nothing() #end
#macro Same(A, B)
  #local S = (dimension_size(A, 1) = dimension_size(B, 1));
  #if (S)
    #for (I, 0, dimension_size(A, 1) - 1)
      #if (vlength(A[I] - B[I]) != 0) #local S = false; #end
    #end
  #end
  S
#end
#macro Disjoint(A, B)
  #local S = true;
  #for (I, 0, dimension_size(A, 1) - 1)
    #for (J, 0, dimension_size(B, 1) - 1)
      #if (vlength(A[I] - B[J]) = 0) #local S = false; #end
    #end
  #end
  S
#end

#layout { inside Obj count 50 seed 7 into A1 macro Nothing }
#layout { inside Obj count 50 seed 7 into A2 macro Nothing }
#layout { inside Obj count 50 seed 8 into B macro Nothing }
Check("same seed same points", Same(A1, A2))
Check("other seed other points", Disjoint(A1, B))

#declare R = seed(7);
#layout { inside Obj count 50 stream R into S1 macro Nothing }
Check("stream seed(7) = seed 7", Same(S1, A1))
#declare Fresh = seed(7);
#declare Ra = rand(R);
#declare Rf = rand(Fresh);
Check("stream advanced", (Ra != Rf))
// The same stream goes on where it stopped: a second layout from it gives
// new points, and 25 + 25 points from one stream are the first 50.
#declare R2 = seed(7);
#layout { inside Obj count 25 stream R2 into T1 macro Nothing }
#layout { inside Obj count 25 stream R2 into T2 macro Nothing }
#declare T = array[50];
#for (I, 0, 24) #declare T[I] = T1[I]; #declare T[25 + I] = T2[I]; #end
Check("stream continues", Same(T, A1))

#layout { inside Obj count 50 into D1 macro Nothing }
#layout { inside Obj count 50 into D2 macro Nothing }
Check("default seed fixed", Same(D1, D2))
