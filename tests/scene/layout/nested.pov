// Layouts nest: the outer layout's macro (a tree on the ground) runs an
// inner layout (leaves on its crown). Each level has its own seed, tries,
// count and `into`; the inner layouts do not disturb the outer stream (the
// trees stand where a layout with an empty macro puts them), and with the
// same seed on a translated crown each tree gets the same leaf pattern.
// expect-exit: 0
// expect-debug: nested outer into PASS$
// expect-debug: nested outer points unchanged by inner layouts PASS$
// expect-debug: nested inner into per tree PASS$
// expect-debug: nested leaves on their crown PASS$
// expect-debug: nested same pattern per tree PASS$
// expect-debug: nested inner early stop is its own PASS$
// expect-debug: nested outer index PASS$
#version 3.7;
#include "layout_check.inc"

#declare Ground = box { <-5, -1, -5>, <5, 0, 5> }
#declare NT = 6;
#declare NL = 20;
#declare Crowns = array[NT];
#declare LeafSets = array[NT];
#declare Indices = array[NT];
#declare InnerFound = array[NT];
#macro Leaf(Q, Nrm) sphere { Q, 0.02 } #end
#macro Loner(Q) #end
#macro Tree(P, Nrm, Col, I)
  #local Crown = P + 2*y;
  cylinder { P, Crown, 0.05 }
  #layout { on_surface sphere { Crown, 0.5 } count NL seed 99 into Leaves macro Leaf }
  // An inner layout that stops early: its warning, its tries.
  #layout { inside sphere { Crown, 0.5 } count 3 min_distance 2 tries 7 seed 5 into Lone macro Loner }
  #declare Crowns[I] = Crown;
  #declare LeafSets[I] = Leaves;
  #declare Indices[I] = I;
  #declare InnerFound[I] = dimension_size(Lone, 1);
#end
#layout { on_top Ground count NT min_distance 1 seed 7 into Trees macro Tree }
#macro Nothing() #end
#layout { on_top Ground count NT min_distance 1 seed 7 into Bare macro Nothing }

Check("nested outer into", (dimension_size(Trees, 1) = NT))
#declare Ok = true;
#for (I, 0, NT - 1)
  #if (vlength(Trees[I] - Bare[I]) != 0) #declare Ok = false; #end
#end
Check("nested outer points unchanged by inner layouts", (Ok))
#declare Ok = true;
#declare OnCrown = true;
#declare SamePattern = true;
#declare IndexOk = true;
#declare LoneOk = true;
#for (I, 0, NT - 1)
  #local L = LeafSets[I];
  #if (dimension_size(L, 1) != NL) #declare Ok = false; #end
  #if (Indices[I] != I) #declare IndexOk = false; #end
  #if (InnerFound[I] != 1) #declare LoneOk = false; #end
  #for (J, 0, dimension_size(L, 1) - 1)
    #if (abs(vlength(L[J] - Crowns[I]) - 0.5) > 1e-6) #declare OnCrown = false; #end
    #if (vlength((L[J] - Crowns[I]) - (LeafSets[0][J] - Crowns[0])) > 1e-6) #declare SamePattern = false; #end
  #end
#end
Check("nested inner into per tree", (Ok))
Check("nested leaves on their crown", (OnCrown))
Check("nested same pattern per tree", (SamePattern))
Check("nested inner early stop is its own", (LoneOk))
Check("nested outer index", (IndexOk))
