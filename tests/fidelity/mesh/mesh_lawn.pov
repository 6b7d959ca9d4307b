// A lawn as one mesh, each kind of triangle a mesh holds: blades of flat
// triangles sharing vertices, smooth-shaded tufts, uv-mapped leaves, a
// texture per triangle from a few declared ones, degenerate triangles (which
// the mesh drops) and an inside_vector. Rendered by ours and by Debian's
// povray (fidelity/mesh/): pixels and statistics must agree.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.2, -3.2> look_at <0, 0.15, 0> angle 50 }
light_source { <-10, 20, -15> color rgb 1 }
light_source { <8, 6, -10> color rgb 0.4 shadowless }
#declare S = seed(42);
#declare Greens = array[4] {
  texture { pigment { rgb <0.15, 0.5, 0.1> } finish { specular 0.3 } },
  texture { pigment { rgb <0.3, 0.6, 0.15> } },
  texture { pigment { rgb <0.45, 0.55, 0.1> } finish { phong 0.5 } },
  texture { uv_mapping pigment { gradient x color_map { [0 rgb <0.1, 0.3, 0>] [1 rgb <0.6, 0.8, 0.2>] } } }
}
#declare Green0 = Greens[0];
#declare Green1 = Greens[1];
#declare Green2 = Greens[2];
#declare Leaf = Greens[3];
mesh {
  #for (K, 0, 5999)
    #local P = <4*rand(S) - 2, 0, 3*rand(S) - 1>;
    #local H = 0.15 + 0.25*rand(S);
    #local W = 0.01 + 0.01*rand(S);
    #local Bend = vrotate(<0.15*H, 0, 0>, <0, 360*rand(S), 0>);
    #local Side = vnormalize(vcross(Bend + <1e-3, 0, 0>, y))*W;
    #local Mid = P + <0, 0.5*H, 0> + 0.3*Bend;
    #local Tip = P + <0, H, 0> + Bend;
    #switch (mod(K, 4))
      #case (0) // a flat blade: three triangles, five vertices
        triangle { P - Side, P + Side, Mid + 0.6*Side texture { Green0 } }
        triangle { P - Side, Mid + 0.6*Side, Mid - 0.6*Side texture { Green1 } }
        triangle { Mid - 0.6*Side, Mid + 0.6*Side, Tip texture { Green2 } }
      #break
      #case (1) // a smooth blade
        #local N = vnormalize(vcross(Side, Tip - P));
        smooth_triangle { P - Side, N, P + Side, N, Mid, vnormalize(N + 0.3*Side/W) texture { Green1 } }
        smooth_triangle { P - Side, N, Mid, vnormalize(N + 0.3*Side/W), Tip, vnormalize(N - 0.3*Side/W) texture { Green0 } }
      #break
      #case (2) // a uv-mapped leaf
        triangle { P - 2*Side, P + 2*Side, Tip uv_vectors <0, 0>, <1, 0>, <0.5, 1> texture { Leaf } }
      #break
      #else // a blade with a texture per corner, and a degenerate one
        triangle { P - Side, P + Side, Tip texture_list { Green0 Green1 Green2 } }
        triangle { P, Mid, Mid }
    #end
  #end
  inside_vector y
}
plane { y, 0 pigment { rgb <0.35, 0.25, 0.15> } }
