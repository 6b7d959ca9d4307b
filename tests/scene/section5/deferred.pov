// deferred (contract section 5): the layout places all its points first,
// declares `into`, then calls the macro at each point in index order. Inside
// the macro the array has its final size and every element is set; Point is
// POINTS[Index]; Normal and Colour are those placement found; neighbour
// queries on the array work from the macro.
// expect-debug: ^#layout at line 43: on_surface uniform placed 300 of 300 points in \d+ tries
// expect-debug: deferred size is final in every call PASS$
// expect-debug: deferred every element set PASS$
// expect-debug: deferred index order PASS$
// expect-debug: deferred point is points index PASS$
// expect-debug: deferred normal and colour kept PASS$
// expect-debug: deferred neighbours seen PASS$
// expect-debug: deferred no points no calls PASS$
#version 3.7;
global_settings { assumed_gamma 1 }
#macro Check(Name, Ok)
  #debug concat(Name, #if (Ok) " PASS\n" #else " FAIL\n" #end)
#end

#declare Calls = 0;
#declare Size_Ok = true;
#declare Order_Ok = true;
#declare Point_Ok = true;
#declare Normal_Ok = true;
#declare Neighbours_Ok = true;
#declare Sum = 0;
#macro Bubble(P, Nrm, Col, Index)
  #if (dimension_size(Pts, 1) != 300) #declare Size_Ok = false; #end
  #if (Calls = 0)  // reading an uninitialised element would stop the parse
    #for (J, 0, dimension_size(Pts, 1) - 1) #declare Sum = Sum + vlength(Pts[J]); #end
  #end
  #if (Index != Calls) #declare Order_Ok = false; #end
  #if (vlength(P - Pts[Index]) != 0) #declare Point_Ok = false; #end
  #if (abs(vlength(Nrm) - 1) > 1e-9 | vdot(Nrm, P) < 0.99 | abs(Col.red - 1) > 1e-9 | Col.green != 0)
    #declare Normal_Ok = false;
  #end
  #local Next = nearest(Pts, P, 2);
  #if (Next = Index | vlength(Pts[Next] - P) < 0.05) #declare Neighbours_Ok = false; #end
  #declare Calls = Calls + 1;
  sphere { P, 0.02 }
#end
union {
  #layout { on_surface sphere { 0, 1 pigment { rgb <1, 0, 0> } } count 300 min_distance 0.05 seed 4 into Pts deferred macro Bubble }
}
Check("deferred size is final in every call", (Size_Ok & Calls = 300))
Check("deferred every element set", (abs(Sum - 300) < 1e-6))
Check("deferred index order", (Order_Ok))
Check("deferred point is points index", (Point_Ok))
Check("deferred normal and colour kept", (Normal_Ok))
Check("deferred neighbours seen", (Neighbours_Ok))

#declare None_Calls = 0;
#macro Never(P) #declare None_Calls = None_Calls + 1; #end
#layout { inside sphere { 0, 1 } count 0 into Empty deferred macro Never }
Check("deferred no points no calls", (None_Calls = 0 & dimension_size(Empty, 1) = 0))
