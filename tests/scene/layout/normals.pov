// Normal: the unit surface normal pointing out of the solid (away from its
// inside), whichever way the ray travelled; for a surface without an inside
// (triangle, mesh without inside_vector) the side the ray came from;
// y for inside.
// expect-exit: 0
// expect-debug: normal sphere on_top max/limit=\S+ PASS$
// expect-debug: normal ellipsoid max/limit=\S+ PASS$
// expect-debug: normal hollow ball outward from the solid PASS$
// expect-debug: normal inverted sphere points to the centre PASS$
// expect-debug: normal triangle faces the ray from above PASS$
// expect-debug: normal mesh faces the ray from above PASS$
// expect-debug: normal triangle both sides for chord PASS$
// expect-debug: normal disc away from its inside PASS$
// expect-debug: normal inside is y PASS$
#version 3.7;
#include "layout_check.inc"

#declare C = <1, -1, 2>;
#macro SphereN(P, Nrm) #declare E = max(E, vlength(Nrm - (P - C)/0.7)); #end
#declare E = 0;
#layout { on_top sphere { C, 0.7 } count 300 seed 1 macro SphereN }
Check_Max("normal sphere on_top", E, 1e-6)

// sphere scaled <2, 1, 1>: the normal is along (x/4, y, z), unit length.
#macro EllN(P, Nrm) #declare E = max(E, vlength(Nrm - vnormalize(<P.x/4, P.y, P.z>))); #end
#declare E = 0;
#layout { on_surface sphere { 0, 1 scale <2, 1, 1> } count 300 seed 2 macro EllN }
Check_Max("normal ellipsoid", E, 1e-6)

// A hollow ball (shell between r 0.5 and 1): on the inner wall the normal
// points to the centre, away from the solid shell.
#macro Hollow(P, Nrm)
  #local R = vlength(P);
  #if (abs(R - 1) < 1e-6)
    #if (vlength(Nrm - P) > 1e-6) #declare Bad = Bad + 1; #end
  #elseif (abs(R - 0.5) < 1e-6)
    #declare Inner = Inner + 1;
    #if (vlength(Nrm + P/R) > 1e-6) #declare Bad = Bad + 1; #end
  #else
    #declare Bad = Bad + 1;
  #end
#end
#declare Bad = 0; #declare Inner = 0;
#layout { on_surface difference { sphere { 0, 1 } sphere { 0, 0.5 } } count 500 seed 3 macro Hollow }
Check("normal hollow ball outward from the solid", ((Bad = 0) & (Inner > 0)))

// An inverted sphere's solid is everything outside it.
#macro Inv(P, Nrm) #if (vlength(Nrm + P) > 1e-6) #declare Bad = Bad + 1; #end #end
#declare Bad = 0;
#layout { on_surface sphere { 0, 1 inverse } count 200 seed 4 macro Inv }
Check("normal inverted sphere points to the centre", (Bad = 0))

// Surfaces without an inside, their own normal pointing down: from above
// the normal faces up, toward where the ray came from.
#macro Up(P, Nrm) #if (vlength(Nrm - y) > 1e-9) #declare Bad = Bad + 1; #end #end
#declare Bad = 0;
#layout { on_top triangle { <0, 0, 0>, <0, 0, 1>, <1, 0, 0> } count 100 seed 5 macro Up }
Check("normal triangle faces the ray from above", (Bad = 0))
#declare Bad = 0;
#layout { on_top mesh { triangle { <0, 0, 0>, <0, 0, 1>, <1, 0, 0> } triangle { <1, 0, 0>, <0, 0, 1>, <1, 0, 1> } }
  count 100 seed 5 macro Up }
Check("normal mesh faces the ray from above", (Bad = 0))
// chord reaches a triangle from both sides: both normals occur, always +-y.
#macro Sides(P, Nrm)
  #if (vlength(Nrm - y) < 1e-9) #declare Ups = Ups + 1;
  #elseif (vlength(Nrm + y) < 1e-9) #declare Downs = Downs + 1;
  #else #declare Bad = Bad + 1; #end
#end
#declare Bad = 0; #declare Ups = 0; #declare Downs = 0;
#layout { on_surface triangle { <0, 0, 0>, <0, 0, 1>, <1, 0, 0> } chord count 200 seed 6 macro Sides }
Check("normal triangle both sides for chord", ((Bad = 0) & (Ups > 50) & (Downs > 50)))

// POV-Ray's disc has an inside: the half-space behind its normal. A disc
// with normal -y has its inside above it, so its outward normal is -y even
// seen from above.
#macro Down(P, Nrm) #if (vlength(Nrm + y) > 1e-9) #declare Bad = Bad + 1; #end #end
#declare Bad = 0;
#layout { on_top disc { 0, -y, 1 } count 100 seed 7 macro Down }
Check("normal disc away from its inside", (Bad = 0))

#macro InY(P, Nrm) #if (vlength(Nrm - y) != 0) #declare Bad = Bad + 1; #end #end
#declare Bad = 0;
#layout { inside sphere { 0, 1 } count 100 seed 8 macro InY }
Check("normal inside is y", (Bad = 0))
