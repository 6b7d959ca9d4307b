// Light types and finishes: spotlight, cylinder light, fading point light,
// reflection, refraction, normals, and fog.
// Regression scene: 160x120, no anti-aliasing, reference/lights_finishes.png.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 }
camera { location <0, 4, -8> look_at <0, 0.5, 0> }
light_source { <0, 8, 0>, rgb <1, 0.9, 0.7> spotlight point_at <0, 0, 0> radius 18 falloff 25 tightness 10 }
light_source { <-6, 3, -2>, rgb <0.3, 0.4, 1> cylinder point_at <0, 0, 1> radius 2 falloff 3 }
light_source { <4, 2, -3>, rgb <1, 0.5, 0.3> fade_distance 3 fade_power 2 }
fog { distance 30 rgb <0.5, 0.5, 0.6> }
plane { y, 0 pigment { hexagon rgb 0.8, rgb 0.5, rgb 0.2 scale 0.6 } finish { reflection 0.15 } }
sphere { <-2, 1, 0>, 1 pigment { rgb <0.9, 0.2, 0.2> } normal { bumps 0.6 scale 0.2 } finish { phong 0.8 } }
sphere { <0, 1, -1>, 1 pigment { rgbf <1, 1, 1, 0.9> } finish { reflection 0.1 specular 0.6 } interior { ior 1.5 } }
box { <-0.8, 0, -0.8>, <0.8, 1.6, 0.8> rotate y * 25 translate <2.2, 0, 0.5>
  pigment { rgb 0.7 } normal { wrinkles 0.5 scale 0.3 } finish { reflection { 0.1, 0.6 } metallic } }
