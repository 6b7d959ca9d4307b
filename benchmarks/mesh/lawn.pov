// A lawn of grass blades from #layout, three triangles a blade (five
// vertices, shared between them), into a mesh or into a union:
//   Declare=BLADES=50000 Declare=MESH=1     150 000 triangles in a mesh
//   Declare=BLADES=50000 Declare=MESH=0     the same triangles in a union
#version 3.7;
#ifndef (BLADES) #declare BLADES = 50000; #end
#ifndef (MESH) #declare MESH = 1; #end
global_settings { assumed_gamma 1 }
camera { location <0, 2, -9> look_at <0, 0, 0> }
light_source { <-20, 40, -30> color rgb 1 }
#declare Ground = box { <-8, -1, -8>, <8, 0, 8> }
#declare S = seed(5);
// A blade bending away from the y axis: base, middle and tip.
#macro Blade(P, Normal, Colour, Index, Accept)
  #local Height = 0.12 + 0.08*rand(S);
  #local Width = 0.006 + 0.004*rand(S);
  #local Bend = vrotate(<0.04*Height, 0, 0>, <0, 360*rand(S), 0>);
  #local Side = vnormalize(vcross(<Bend.x, 0, Bend.z> + <1e-3, 0, 0>, y))*Width;
  #local Mid = P + <0, 0.55*Height, 0> + 0.3*Bend;
  #local Tip = P + <0, Height, 0> + Bend;
  triangle { P - Side, P + Side, Mid + 0.6*Side }
  triangle { P - Side, Mid + 0.6*Side, Mid - 0.6*Side }
  triangle { Mid - 0.6*Side, Mid + 0.6*Side, Tip }
#end
#if (MESH)
  mesh { #layout { on_top Ground count BLADES seed 1 macro Blade } pigment { rgb <0.2, 0.5, 0.1> } }
#else
  union { #layout { on_top Ground count BLADES seed 1 macro Blade } pigment { rgb <0.2, 0.5, 0.1> } }
#end
box { <-8, -1, -8>, <8, 0, 8> pigment { rgb <0.3, 0.2, 0.1> } }
