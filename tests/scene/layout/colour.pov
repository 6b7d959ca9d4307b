// Colour: the layout object's pigment colour at the point, without
// lighting: a gradient pigment gives the gradient's colour at the point
// (on the surface, on top, inside); on CSG, the texture of the part hit;
// the texture follows the object's transformation; filter and transmit
// come through; a texture_map gives its first entry's pigment.
// expect-exit: 0
// expect-debug: colour gradient on_surface max/limit=\S+ PASS$
// expect-debug: colour gradient on_top max/limit=\S+ PASS$
// expect-debug: colour gradient inside max/limit=\S+ PASS$
// expect-debug: colour CSG part max/limit=\S+ PASS$
// expect-debug: colour transformed max/limit=\S+ PASS$
// expect-debug: colour texture_map first entry max/limit=\S+ PASS$
#version 3.7;
#include "layout_check.inc"

// red = x, blue = 1 - x, transmit 0.25
#declare Ramp = pigment { gradient x color_map { [0 rgbt <0, 0, 1, 0.25>] [1 rgbt <1, 0, 0, 0.25>] } }
#declare Slab = box { <0.1, 0, 0>, <0.9, 1, 1> pigment { Ramp } }
#macro Err(C, Want)
  (abs(C.red - Want.red) + abs(C.green - Want.green) + abs(C.blue - Want.blue)
   + abs(C.filter - Want.filter) + abs(C.transmit - Want.transmit))
#end
#macro Tally(P, Nrm, C)
  #declare E = max(E, Err(C, rgbt <P.x, 0, 1 - P.x, 0.25>));
#end
#declare E = 0;
#layout { on_surface Slab count 500 seed 1 macro Tally }
Check_Max("colour gradient on_surface", E, 1e-6)
#declare E = 0;
#layout { on_top Slab count 500 seed 2 macro Tally }
Check_Max("colour gradient on_top", E, 1e-6)
#declare E = 0;
#layout { inside Slab count 500 seed 3 macro Tally }
Check_Max("colour gradient inside", E, 1e-6)

// Two parts, two pigments: the colour of the part the point is on.
#declare Two = union {
  box { <-1, 0, 0>, <0, 1, 1> pigment { rgb <1, 0, 0> } }
  box { <0, 0, 0>, <1, 1, 1> pigment { rgb <0, 1, 0> } }
}
#macro Part(P, Nrm, C)
  #if (P.x < 0) #local W = rgb <1, 0, 0>; #else #local W = rgb <0, 1, 0>; #end
  #if (P.x != 0) #declare E = max(E, Err(C, W)); #end
#end
#declare E = 0;
#layout { on_surface Two count 500 seed 4 macro Part }
Check_Max("colour CSG part", E, 1e-6)

// Texture moves with the object: red = local y = P.y - 2.
#declare Moved = sphere { <0, 0.5, 0>, 0.4
  pigment { gradient y color_map { [0 rgb 0] [1 rgb <1, 0, 0>] } }
  translate <3, 2, 1>
}
#macro Local(P, Nrm, C)
  #declare E = max(E, Err(C, rgb <P.y - 2, 0, 0>));
#end
#declare E = 0;
#layout { on_surface Moved count 500 seed 5 macro Local }
Check_Max("colour transformed", E, 1e-6)

// texture_map: the first entry's pigment, everywhere (a documented limit).
#declare Mapped = box { 0, 1
  texture { gradient x texture_map { [0 pigment { rgb <0, 1, 0> }] [1 pigment { rgb <1, 1, 1> }] } }
}
#macro First(P, Nrm, C)
  #declare E = max(E, Err(C, rgb <0, 1, 0>));
#end
#declare E = 0;
#layout { on_surface Mapped count 200 seed 6 macro First }
Check_Max("colour texture_map first entry", E, 1e-6)
