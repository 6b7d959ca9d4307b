// `into POINTS`: an array of the accepted points, in order, sized to the
// number found (also when fewer than count were found, and when none);
// it replaces an earlier identifier of that name.
// expect-exit: 0
// expect-debug: into size = count PASS$
// expect-debug: into order = Index order PASS$
// expect-debug: into size = found PASS$
// expect-debug: into empty PASS$
// expect-debug: into count 0 PASS$
// expect-debug: into replaces PASS$
// expect-debug: into visible to a later layout's macro PASS$
#version 3.7;
#include "layout_check.inc"

#declare Seen = array[300];
#macro Record(P, Nrm, Col, Index)
  #declare Seen[Index] = P;
#end
#layout { inside sphere { 0, 1 } count 300 seed 9 into Pts macro Record }
Check("into size = count", (dimension_size(Pts, 1) = 300))
#declare Ok = true;
#for (I, 0, 299)
  #if (vlength(Pts[I] - Seen[I]) != 0) #declare Ok = false; #end
#end
Check("into order = Index order", (Ok))

#macro Nothing() #end
// Only one point fits: 1 of 10, with a warning.
#layout { inside box { 0, 1 } count 10 min_distance 5 tries 50 seed 1 into Few macro Nothing }
Check("into size = found", (dimension_size(Few, 1) = 1))
// A macro that refuses every point leaves an empty array.
#macro RefuseAll(P, N, C, I, A) #declare A = false; #end
#layout { inside box { 0, 1 } count 10 tries 5 seed 1 into NoneFound macro RefuseAll }
Check("into empty", (dimension_size(NoneFound, 1) = 0))
#layout { inside box { 0, 1 } count 0 into Zero macro Nothing }
Check("into count 0", (dimension_size(Zero, 1) = 0))

#declare Again = 5;
#layout { inside box { 0, 1 } count 3 seed 2 into Again macro Nothing }
Check("into replaces", (dimension_size(Again, 1) = 3))

// A later layout's macro looks at the earlier points.
#declare Near = 0;
#macro CountNear(P)
  #for (I, 0, dimension_size(Pts, 1) - 1)
    #if (vlength(Pts[I] - P) < 0.2) #declare Near = Near + 1; #end
  #end
#end
#layout { inside sphere { 0, 1 } count 10 seed 10 macro CountNear }
Check("into visible to a later layout's macro", (Near > 0))
