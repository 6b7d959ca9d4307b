// #layout along SPLINE count N: N points at equal arc length along a
// linear spline (exact), both ends included; Normal is the unit tangent;
// Colour is white; Index counts. closed: a ring of N on a closed path,
// spacing L / N, the end not repeated.
// expect-debug: #layout at line 23: along placed 6 of 6 points
// expect-debug: row at equal arc length PASS$
// expect-debug: row tangents PASS$
// expect-debug: row ends PASS$
// expect-debug: ring of 8 PASS$
#version 3.7;
#include "layout_check.inc"

// Segments of length 5, 2 and 3 (total 10): points every 2 along the path.
#declare Path = spline { linear_spline 0, <0, 0, 0> 1, <3, 4, 0> 3, <3, 4, 2> 4, <3, 4, 5> }
#declare Expected = array[6] { <0, 0, 0>, <1.2, 1.6, 0>, <2.4, 3.2, 0>, <3, 4, 1>, <3, 4, 3>, <3, 4, 5> }
#declare Tangent = array[6] { <0.6, 0.8, 0>, <0.6, 0.8, 0>, <0.6, 0.8, 0>, z, z, z }
#declare Ok = true; #declare Tan = true; #declare N = 0;
#macro Row(P, Normal, Colour, Index)
  #if (vlength(P - Expected[Index]) > 1e-9) #declare Ok = false; #end
  #if (vlength(Normal - Tangent[Index]) > 1e-6 | Colour.red != 1 | Colour.green != 1 | Colour.blue != 1) #declare Tan = false; #end
  #declare N = N + 1;
#end
#layout { along Path count 6 into Row_Points macro Row }
Check("row at equal arc length", (Ok & (N = 6)))
Check("row tangents", Tan)
Check("row ends", ((vlength(Row_Points[0]) = 0) & (vlength(Row_Points[5] - <3, 4, 5>) < 1e-12)))

// A closed square path of side 2 (length 8): 8 chairs one unit apart, the start not repeated.
#declare Square = spline { linear_spline 0, <0, 0, 0> 1, <2, 0, 0> 2, <2, 0, 2> 3, <0, 0, 2> 4, <0, 0, 0> }
#declare Chairs = array[8] { <0, 0, 0>, <1, 0, 0>, <2, 0, 0>, <2, 0, 1>, <2, 0, 2>, <1, 0, 2>, <0, 0, 2>, <0, 0, 1> }
#declare Ring_Ok = true;
#macro Chair(P, Normal, Colour, Index)
  #if (vlength(P - Chairs[Index]) > 1e-9) #declare Ring_Ok = false; #end
#end
#layout { along Square count 8 closed into Ring macro Chair }
Check("ring of 8", (Ring_Ok & (dimension_size(Ring, 1) = 8)))
