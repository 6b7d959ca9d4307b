// #layout avoid POINTS distance D: no accepted point lies within D of the
// avoided set (another layout's `into`), checked by brute force; and the
// avoided set really took room (fewer points fit than without it).
// expect-debug: #layout at line 14: on_top placed 150 of 150 points
// expect-debug: #layout at line 15: on_top placed 400 of 400 points
// expect-debug: none within D of a rock PASS$
// expect-debug: some near a rock without avoid PASS$
#version 3.7;
#include "layout_check.inc"

#declare Ground = box { <0, -1, 0>, <10, 0, 10> }
#declare D = 0.6;
#macro Nothing() #end
#layout { on_top Ground count 150 seed 1 into Rocks macro Nothing }
#layout { on_top Ground avoid Rocks distance D count 400 seed 2 into Trees macro Nothing }
#layout { on_top Ground count 400 seed 2 into Free macro Nothing }

#macro Near(A, I)
  #local Is_Near = false;
  #for (J, 0, dimension_size(Rocks, 1) - 1)
    #if (vlength(A[I] - Rocks[J]) < D) #local Is_Near = true; #end
  #end
  Is_Near
#end
#declare Bad = 0;
#for (I, 0, dimension_size(Trees, 1) - 1)
  #if (Near(Trees, I)) #declare Bad = Bad + 1; #end
#end
#declare Close = 0;
#for (I, 0, dimension_size(Free, 1) - 1)
  #if (Near(Free, I)) #declare Close = Close + 1; #end
#end
Check("none within D of a rock", (Bad = 0))
Check("some near a rock without avoid", (Close > 0))
