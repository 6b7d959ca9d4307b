// #layout works on any object POV-Ray parses: an isosurface, a height
// field, a mesh and a text object, each checked against its own geometry.
// expect-debug: ^isosurface points=300 off_surface=0$
// expect-debug: ^height_field points=300 not_topmost=0$
// expect-debug: ^mesh points=300 off_triangle=0$
// expect-debug: ^text points=300 outside_box=0$
#version 3.7;
global_settings { assumed_gamma 1 }
#macro Nothing() #end

// Isosurface: a unit sphere; every point at distance 1 from the centre.
#declare Sphere_Iso = isosurface {
  function { x*x + y*y + z*z - 1 } contained_by { box { -2, 2 } }
  max_gradient 5 all_intersections accuracy 0.0001
}
#layout { on_surface Sphere_Iso uniform count 300 seed 1 into Iso macro Nothing }
#declare Bad = 0;
#for (I, 0, dimension_size(Iso, 1) - 1)
  #if (abs(vlength(Iso[I]) - 1) > 0.001) #declare Bad = Bad + 1; #end
#end
#debug concat("isosurface points=", str(dimension_size(Iso, 1), 0, 0), " off_surface=", str(Bad, 0, 0), "\n")

// Height field: every on_top point is where a ray from above first hits.
#declare Field = height_field { function 64, 64 { 0.5 + 0.3 * sin(x * 6) * cos(y * 5) } scale <4, 1, 4> }
#layout { on_top Field count 300 seed 2 into Top macro Nothing }
#declare Bad = 0;
#for (I, 0, dimension_size(Top, 1) - 1)
  #declare N = <0, 0, 0>;
  #declare H = trace(Field, <Top[I].x, 10, Top[I].z>, -y, N);
  #if (vlength(N) = 0 | abs(H.y - Top[I].y) > 1e-6) #declare Bad = Bad + 1; #end
#end
#debug concat("height_field points=", str(dimension_size(Top, 1), 0, 0), " not_topmost=", str(Bad, 0, 0), "\n")

// Mesh: one triangle in the z = 0 plane, x, y >= 0, x + y <= 1.
#declare Tri = mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } }
#layout { on_surface Tri uniform count 300 seed 3 into Flat macro Nothing }
#declare Bad = 0;
#for (I, 0, dimension_size(Flat, 1) - 1)
  #declare P = Flat[I];
  #if (abs(P.z) > 1e-6 | P.x < -1e-6 | P.y < -1e-6 | P.x + P.y > 1 + 1e-6) #declare Bad = Bad + 1; #end
#end
#debug concat("mesh points=", str(dimension_size(Flat, 1), 0, 0), " off_triangle=", str(Bad, 0, 0), "\n")

// Text: points on the glyphs' surface, inside the object's bounding box.
#declare Word = text { ttf "crystal.ttf" "Mass" 0.2, 0 }
#layout { on_surface Word uniform count 300 seed 4 into Glyphs macro Nothing }
#declare Lo = min_extent(Word) - 1e-6;
#declare Hi = max_extent(Word) + 1e-6;
#declare Bad = 0;
#for (I, 0, dimension_size(Glyphs, 1) - 1)
  #declare P = Glyphs[I];
  #if (P.x < Lo.x | P.y < Lo.y | P.z < Lo.z | P.x > Hi.x | P.y > Hi.y | P.z > Hi.z) #declare Bad = Bad + 1; #end
#end
#debug concat("text points=", str(dimension_size(Glyphs, 1), 0, 0), " outside_box=", str(Bad, 0, 0), "\n")
