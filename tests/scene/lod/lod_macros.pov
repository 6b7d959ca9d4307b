// massscene.inc's level-of-detail macros (contract section 5): Mass_Detail
// at, between and beyond NEAR and FAR, in every direction from the camera;
// Mass_In_View on the cone's edge, just inside and outside it, with and
// without MARGIN, behind the camera and at the camera.
// expect-debug: detail at near PASS$
// expect-debug: detail nearer than near PASS$
// expect-debug: detail at far PASS$
// expect-debug: detail beyond far PASS$
// expect-debug: detail linear between PASS$
// expect-debug: detail any direction PASS$
// expect-debug: detail step when near equals far PASS$
// expect-debug: view on the axis PASS$
// expect-debug: view just inside the edge PASS$
// expect-debug: view just outside the edge PASS$
// expect-debug: view margin widens PASS$
// expect-debug: view negative margin narrows PASS$
// expect-debug: view behind the camera PASS$
// expect-debug: view at the camera PASS$
// expect-debug: view wide cone PASS$
// expect-debug: view in a layout macro PASS$
#version 3.7;
#include "massscene.inc"

#macro Check(Name, Ok)
  #debug concat(Name, #if (Ok) " PASS\n" #else " FAIL\n" #end)
#end

#declare Cam = <1, 2, -3>;
#declare Look = <1, 2, 7>;  // along +z
#declare Fov = 60;

Check("detail at near", (Mass_Detail(Cam + <0, 0, 10>, Cam, 10, 50) = 1))
Check("detail nearer than near", (Mass_Detail(Cam + <0, 1, 2>, Cam, 10, 50) = 1 & Mass_Detail(Cam, Cam, 10, 50) = 1))
Check("detail at far", (Mass_Detail(Cam + <0, 0, 50>, Cam, 10, 50) = 0))
Check("detail beyond far", (Mass_Detail(Cam + <0, 0, 1e6>, Cam, 10, 50) = 0))
#declare Ok = true;
#for (D, 10, 50, 2.5)
  #declare Expected = (50 - D) / 40;
  #if (abs(Mass_Detail(Cam + <0, 0, D>, Cam, 10, 50) - Expected) > 1e-12) #declare Ok = false; #end
#end
Check("detail linear between", (Ok & abs(Mass_Detail(Cam + <0, 0, 30>, Cam, 10, 50) - 0.5) < 1e-12))
#declare Dir = vnormalize(<3, -4, 12>);
Check("detail any direction", (abs(Mass_Detail(Cam + 20 * Dir, Cam, 10, 50) - 0.75) < 1e-12
                               & abs(Mass_Detail(Cam - 20 * Dir, Cam, 10, 50) - 0.75) < 1e-12))
Check("detail step when near equals far", (Mass_Detail(Cam + <5, 0, 0>, Cam, 5, 5) = 1
                                           & Mass_Detail(Cam + <5.001, 0, 0>, Cam, 5, 5) = 0))

// A point at angle A (degrees) off the axis, in the x-z plane or the y-z plane.
#macro Off_Axis(A, Vertical)
  (Cam + 10 * #if (Vertical) <0, sind(A), cosd(A)> #else <sind(A), 0, cosd(A)> #end)
#end
#macro sind(A) sin(radians(A)) #end
#macro cosd(A) cos(radians(A)) #end

Check("view on the axis", (Mass_In_View(Cam + <0, 0, 3>, Cam, Look, Fov, 0)))
Check("view just inside the edge", (Mass_In_View(Off_Axis(29.99, false), Cam, Look, Fov, 0)
                                    & Mass_In_View(Off_Axis(-29.99, false), Cam, Look, Fov, 0)
                                    & Mass_In_View(Off_Axis(29.99, true), Cam, Look, Fov, 0)))
Check("view just outside the edge", (!Mass_In_View(Off_Axis(30.01, false), Cam, Look, Fov, 0)
                                     & !Mass_In_View(Off_Axis(-30.01, true), Cam, Look, Fov, 0)))
Check("view margin widens", (Mass_In_View(Off_Axis(34.99, false), Cam, Look, Fov, 5)
                             & !Mass_In_View(Off_Axis(35.01, false), Cam, Look, Fov, 5)))
Check("view negative margin narrows", (!Mass_In_View(Off_Axis(25.01, false), Cam, Look, Fov, -5)
                                       & Mass_In_View(Off_Axis(24.99, false), Cam, Look, Fov, -5)))
Check("view behind the camera", (!Mass_In_View(Cam - <0, 0, 5>, Cam, Look, Fov, 60)
                                 & Mass_In_View(Cam - <0, 0, 5>, Cam, Look, Fov, 151)))
Check("view at the camera", (Mass_In_View(Cam, Cam, Look, Fov, 0)))
Check("view wide cone", (Mass_In_View(Off_Axis(99.99, false), Cam, Look, 200, 0)
                         & !Mass_In_View(Off_Axis(100.01, false), Cam, Look, 200, 0)))

// Inside a layout macro, refusing with Accept: every accepted point is in
// view and nearer than FAR would make it vanish, and some were refused.
#declare Refused = 0;
#declare Bad = 0;
#macro Lod_Point(P, Nrm, Col, Index, Accept)
  #if (!Mass_In_View(P, Cam, Look, Fov, 0) | Mass_Detail(P, Cam, 2, 8) = 0)
    #declare Accept = false;
    #declare Refused = Refused + 1;
  #else
    #if (vlength(P - Cam) >= 8) #declare Bad = Bad + 1; #end
    sphere { P, 0.01 }
  #end
#end
#layout { inside box { Cam - 10, Cam + 10 } count 200 seed 3 into Seen macro Lod_Point }
#declare Outside = 0;
#for (I, 0, dimension_size(Seen, 1) - 1)
  #if (degrees(acos(vdot(vnormalize(Seen[I] - Cam), z))) > 30) #declare Outside = Outside + 1; #end
#end
Check("view in a layout macro", (dimension_size(Seen, 1) = 200 & Outside = 0 & Bad = 0 & Refused > 200))
