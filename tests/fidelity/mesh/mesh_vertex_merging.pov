// Which vertices a mesh merges, made visible. A mesh merges a vertex with
// the latest one it kept in the same bucket of upstream's hash that lies
// within EPSILON (1e-10) per component. Here 80 small meshes, fans of eight
// triangles whose hub is given x offsets a fraction of EPSILON apart, so
// that some merge and some do not. Two fans make a square coloured by their
// extents, which are those of the vertices they kept. Eight more
// meshes hold two vertices 5.8e-11 apart but in different buckets, which
// must not merge. Rendered by ours and by Debian's povray (fidelity/mesh/),
// the squares agree only if both keep the same vertices. (Which of two
// kept vertices a third merges with moves nothing a render shows: the
// triangle's plane comes from its own corners; the unit test
// EpsilonPointIndex.LatestMatchWins checks that rule.)
#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <4, 3, -10> look_at <4, 3, 0> right 8*x up 6*y }
#declare S = seed(12);

// Offsets 0.6e-10 apart: neighbours merge, second neighbours do not.
#macro Tiny() ((floor(rand(S)*13) - 6)*0.6e-10) #end
// A fan of eight triangles around a hub at the origin, each with its own
// offset in x; the rims at x = Side. The mesh's extent on the hub's side is
// the lowest (Side = 1) or highest (Side = -1) offset of the hubs it kept.
#macro Fan(Side)
  mesh {
    #for (T, 0, 7)
      triangle { <Tiny(), 0, 0>, <Side, cos(T*pi/4), sin(T*pi/4)>, <Side, cos((T + 1)*pi/4), sin((T + 1)*pi/4)> }
    #end
  }
#end
// Two floats 5.8e-11 apart on either side of 1/1423.6, where upstream's hash
// of z changes: within EPSILON, but in different buckets. The first triangle
// has <0, 0, Z_High>, the second <0, 0, Z_Low>, all else z >= 1: the mesh's
// minimum z is Z_Low unless Z_Low merged into Z_High.
#declare Z_Low = 0.000702444463968277;
#declare Z_High = 0.0007024445221759379;
#macro Straddle()
  mesh {
    triangle { <0, 0, Z_High>, <Tiny(), 1, 1>, <Tiny(), 0, 2> }
    triangle { <0, 0, Z_Low>, <Tiny(), 0, 2>, <Tiny(), 1, 2> }
  }
#end

// A channel from a value in [-3.6e-10, 3.6e-10]: 0.6e-10 is 0.08, 20/255.
#macro Shade(V) (0.5 + V*1.3e9) #end
#for (I, 0, 7)
  #for (J, 0, 5)
    #if (J < 5)
      #local Low = Fan(1)
      #local High = Fan(-1)
      #local Colour = <Shade(min_extent(Low).x), Shade(max_extent(High).x), 0.5>;
    #else
      #local M = Straddle()
      #local Colour = <Shade(min_extent(M).x), Shade(max_extent(M).x), (min_extent(M).z - Z_Low)/(Z_High - Z_Low)>;
    #end
    box { <I + 0.1, J + 0.1, 0>, <I + 0.9, J + 0.9, 1>
      pigment { rgb Colour }
      finish { ambient 1 diffuse 0 } }
  #end
#end
