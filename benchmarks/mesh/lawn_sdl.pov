// lawn.pov's blades from an SDL loop instead of #layout, so that Debian's
// povray parses it too (benchmarks/mesh/run.sh):
//   Declare=MESH=1 a mesh, Declare=MESH=0 a union; 50 000 blades, 150 000 triangles
#version 3.7;
global_settings { assumed_gamma 1 }
#ifndef (MESH) #declare MESH = 1; #end
#declare S = seed(5);
#macro Blade(P)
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
#if (MESH) mesh { #else union { #end
  #for (I, 1, 50000) Blade(<16*rand(S) - 8, 0, 16*rand(S) - 8>) #end
  pigment { rgb <0.2, 0.5, 0.1> }
}
