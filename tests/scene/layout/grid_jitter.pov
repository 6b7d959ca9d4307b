// #layout grid with jitter 1: one point per lattice cell (stratified
// sampling), uniform within it: over 30 layouts of 4 x 3 x 2 cells the
// position within the cell, in 3 x 3 x 3 parts, passes a chi-square test.
// jitter 0.5 keeps each point in the middle half of its cell.
// expect-debug: one point per cell PASS$
// expect-debug: within the cell n=720 df=26 chi2=\S+ limit=\S+ PASS$
// expect-debug: jitter 0.5 middle half PASS$
#version 3.7;
#include "layout_check.inc"

#declare Cells = array[24];
#declare Parts = array[27];
#for (I, 0, 26) #declare Parts[I] = 0; #end
#declare Uniform27 = array[27];
#for (I, 0, 26) #declare Uniform27[I] = 1/27; #end
#declare Once = true;
#macro Cell(P)
  #local C = <floor(P.x), floor(P.y), floor(P.z)>;
  #local F = P - C;
  #declare Cells[C.x + 4*(C.z + 2*C.y)] = Cells[C.x + 4*(C.z + 2*C.y)] + 1;
  #local I = min(2, floor(F.x*3)) + 3*min(2, floor(F.y*3)) + 9*min(2, floor(F.z*3));
  #declare Parts[I] = Parts[I] + 1;
#end
#for (S, 1, 30)
  #for (I, 0, 23) #declare Cells[I] = 0; #end
  #layout { inside box { 0, <4, 3, 2> } grid 1 jitter 1 seed S macro Cell }
  #for (I, 0, 23) #if (Cells[I] != 1) #declare Once = false; #end #end
#end
Check("one point per cell", Once)
Check_Chi2("within the cell", Parts, Uniform27)

#declare Mid = true;
#macro Middle(P)
  #local F = P - <floor(P.x), floor(P.y), floor(P.z)>;
  #if (F.x < 0.25 | F.x > 0.75 | F.z < 0.25 | F.z > 0.75) #declare Mid = false; #end
#end
#layout { on_top box { 0, <4, 1, 4> } grid 1 jitter 0.5 seed 9 macro Middle }
Check("jitter 0.5 middle half", Mid)
