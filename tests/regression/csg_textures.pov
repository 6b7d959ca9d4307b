// CSG (difference, intersection, union, merge) with procedural pigments.
// Regression scene: rendered 160x120 without anti-aliasing, compared with
// reference/csg_textures.png.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <6, 9, -6>, rgb 1 }
light_source { <-6, 4, -3>, rgb 0.3 shadowless }
background { rgb <0.6, 0.7, 0.9> }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.3 scale 0.75 } }

// a cube with a spherical bite and a hole drilled through it
difference {
  box { -1, 1 }
  sphere { <0.6, 0.6, -0.6>, 0.9 }
  cylinder { <0, 0, -2>, <0, 0, 2>, 0.35 }
  pigment { marble turbulence 0.6 color_map { [0 Gray90] [0.7 Gray40] [1 Black] } scale 0.6 }
  finish { specular 0.4 roughness 0.02 }
  rotate y * 30 translate <-2, 1, 0>
}

// a lens: the intersection of two spheres
intersection {
  sphere { <0, 0, -0.6>, 1 }
  sphere { <0, 0, 0.6>, 1 }
  pigment { gradient y color_map { [0 Red] [0.5 Yellow] [1 Red] } scale 0.5 }
  rotate x * -20 translate <0, 1, 0>
}

// a merged cross of cylinders with a brick pattern
merge {
  cylinder { <-0.9, 0, 0>, <0.9, 0, 0>, 0.3 }
  cylinder { <0, -0.9, 0>, <0, 0.9, 0>, 0.3 }
  cylinder { <0, 0, -0.9>, <0, 0, 0.9>, 0.3 }
  pigment { brick Gray80, rgb <0.7, 0.25, 0.1> brick_size <0.5, 0.15, 0.25> mortar 0.02 }
  rotate <20, 35, 0> translate <2.1, 1, 0.3>
}

// a union of a torus and a cone, transparent
union {
  torus { 0.6, 0.12 }
  cone { <0, 0, 0>, 0.5, <0, 1.2, 0>, 0 }
  pigment { rgbf <0.3, 0.8, 0.4, 0.6> }
  translate <0.2, 0.12, -2.2>
}
