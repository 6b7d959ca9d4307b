// #layout density pigment: a checker of grey 1 and 0.25 on top of a plane
// (a wide box, top at y = 0.5) keeps candidates on the white squares with
// probability 1 and on the grey ones with 0.25; the squares have equal
// areas, so the shares are 0.8 and 0.2 (4 : 1).
// expect-debug: #layout at line 20: on_top placed 8000 of 8000 points
// expect-debug: white share k=\d+ n=8000 .* PASS$
// expect-debug: every point on the plane PASS$
#version 3.7;
#include "layout_check.inc"

#declare Checker = pigment { checker rgb 1, rgb 0.25 }
#declare Grey = function { pigment { Checker } }
#declare White = 0;
#declare Off = 0;
#macro Count(P)
  #if (Grey(P.x, P.y, P.z).gray > 0.5) #declare White = White + 1; #end
  #if (abs(P.y - 0.5) > 1e-9) #declare Off = Off + 1; #end
#end
#declare Plane = box { <-4, -1, -4>, <4, 0.5, 4> }
#layout {
  on_top Plane density pigment { Checker } count 8000 seed 4 macro Count
}
Check_Share("white share", White, 8000, 0.8)
Check("every point on the plane", (Off = 0))
