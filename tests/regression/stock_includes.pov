// Objects and textures from the stock include files (shapes, woods, metals,
// stones, glass) and TrueType text: the include path is part of the contract.
// Regression scene: 160x120, no anti-aliasing, reference/stock_includes.png.
#version 3.7;
#include "colors.inc"
#include "shapes.inc"
#include "woods.inc"
#include "metals.inc"
#include "stones.inc"
#include "glass.inc"
global_settings { assumed_gamma 1 }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> }
light_source { <-5, 8, -6>, rgb 1 }
light_source { <4, 3, -8>, rgb 0.4 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.8, 0.85, 1>] [1 rgb <0.2, 0.3, 0.7>] } } }
// T_Stone2: the stone textures with crand (T_Stone8, 11-18) are grainy with a
// per-thread random sequence, so they never render the same twice.
plane { y, 0 texture { T_Stone2 scale 2 } }

object { Round_Box(<-0.7, 0, -0.7>, <0.7, 1.4, 0.7>, 0.2, 0) texture { T_Wood10 scale 0.4 } translate x * -2 }
sphere { <0, 0.8, 0>, 0.8 texture { T_Chrome_4D } }
object { Supercone(<0, 0, 0>, 0.6, 0.4, <0, 1.5, 0>, 0.2, 0.5) texture { T_Gold_3C } translate x * 2 }
text {
  ttf "timrom.ttf" "POV" 0.2, 0
  material { texture { pigment { rgbf <0.9, 0.95, 1, 0.8> } finish { F_Glass1 } } interior { I_Glass1 } }
  scale 0.8 translate <-0.8, 0.01, -1.8>
}
