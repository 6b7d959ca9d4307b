// spin.pov -- the farm tests' animation: a #layout whose seed is the frame
// number, seen by a camera that turns with the clock, so every frame differs.
//   povray +KFI1 +KFF6 spin.pov
#version 3.7;
global_settings { assumed_gamma 1 }
background { color rgb <0.9, 0.93, 1> }
camera { location vrotate(<0, 2, -5>, 60 * clock * y) look_at <0, 0.5, 0> angle 40 }
light_source { <-5, 10, -8> color rgb 1 }
#declare Ball = sphere { <0, 0.8, 0>, 0.8 }
#macro Dot(P, Nrm, Colour, Index)
  sphere { P + 0.03 * Nrm, 0.05 pigment { color rgb <1, 0.3 + 0.7 * mod(Index, 2), 0.2> } }
#end
#layout { on_surface Ball uniform count 300 min_distance 0.06 seed frame_number macro Dot }
object { Ball pigment { color rgb <0.2, 0.5, 0.3> } }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.6 } }
