// The scene of the determinism_*.pov tests: a layout of each placement on a
// CSG body, and a checksum of each one's points (order and every digit shown).
#include "layout_check.inc"
camera { location <0, 2, -6> look_at 0 }
light_source { <5, 10, -10> color rgb 1 }

#declare Body = union {
  sphere { <0, 0, 0>, 1 }
  sphere { <0, 1.2, 0>, 0.6 }
  cylinder { <-1.3, 0.3, 0>, <1.3, 0.3, 0>, 0.25 }
  box { <-0.5, -1.2, -0.5>, <0.5, -0.8, 0.5> }
}
#macro Dot(P) sphere { P, 0.02 pigment { rgb 1 } } #end
#layout { inside Body count 500 min_distance 0.05 seed 1 into PIn macro Dot }
#layout { on_top Body count 500 min_distance 0.05 seed 2 into PTop macro Dot }
#layout { on_surface Body uniform count 500 min_distance 0.05 seed 3 into PUni macro Dot }
#layout { on_surface Body chord count 500 min_distance 0.05 seed 4 into PChord macro Dot }
#layout { on_surface Body probe count 500 min_distance 0.05 seed 5 into PProbe macro Dot }
#debug concat("checksum inside=", str(Points_Checksum(PIn), 0, 6), "\n")
#debug concat("checksum on_top=", str(Points_Checksum(PTop), 0, 6), "\n")
#debug concat("checksum uniform=", str(Points_Checksum(PUni), 0, 6), "\n")
#debug concat("checksum chord=", str(Points_Checksum(PChord), 0, 6), "\n")
#debug concat("checksum probe=", str(Points_Checksum(PProbe), 0, 6), "\n")
object { Body pigment { rgb <0.5, 0.3, 0.2> } }
