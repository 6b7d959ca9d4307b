// #layout on_surface uniform on a box <0,0,0>,<1,2,3>: each face gets its
// share of the area (x faces 6, y faces 3, z faces 2 each, of 22), and
// every point lies on a face.
// expect-exit: 0
// expect-debug: box faces n=12000 df=5 chi2=\S+ limit=\S+ PASS$
// expect-debug: box every point on a face PASS$
#version 3.7;
#include "layout_check.inc"

#declare Counts = array[6] { 0, 0, 0, 0, 0, 0 }
#declare Off = 0;
#macro Face(P)
  #local E = 1e-6;
  #if (abs(P.x) < E)        #declare Counts[0] = Counts[0] + 1;
  #elseif (abs(P.x - 1) < E) #declare Counts[1] = Counts[1] + 1;
  #elseif (abs(P.y) < E)     #declare Counts[2] = Counts[2] + 1;
  #elseif (abs(P.y - 2) < E) #declare Counts[3] = Counts[3] + 1;
  #elseif (abs(P.z) < E)     #declare Counts[4] = Counts[4] + 1;
  #elseif (abs(P.z - 3) < E) #declare Counts[5] = Counts[5] + 1;
  #else #declare Off = Off + 1;
  #end
#end
#layout { on_surface box { <0, 0, 0>, <1, 2, 3> } uniform count 12000 seed 3 macro Face }

#declare Shares = array[6] { 6, 6, 3, 3, 2, 2 }
Check_Chi2("box faces", Counts, Shares)
Check("box every point on a face", (Off = 0))
