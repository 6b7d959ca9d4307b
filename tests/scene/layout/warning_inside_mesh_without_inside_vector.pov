// #layout inside a mesh without inside_vector: POV-Ray's inside test never
// holds, so no point is found; the give-up warning says why and what to do.
// The same mesh with an inside_vector finds its points.
// expect-warning: warning_inside_mesh_without_inside_vector\.pov' line 14: Parse Warning: #layout at line 14: gave up after 1000 unsuccessful tries in a row; found 0 of 3 points; the object is, or has a part that is, a surface without an inside \(a mesh without inside_vector, a triangle, a bicubic_patch, \.\.\.\), where 'inside' never finds a point: give a closed mesh an inside_vector\.
// expect-debug: ^found 3$
#version 3.7;
#macro M(P) #end
#macro Tetrahedron()
  triangle { <0,0,0>, <1,0,0>, <0,1,0> } triangle { <0,0,0>, <0,0,1>, <1,0,0> }
  triangle { <0,0,0>, <0,1,0>, <0,0,1> } triangle { <1,0,0>, <0,1,0>, <0,0,1> }
#end
#declare Open = mesh { Tetrahedron() }
#declare Closed = mesh { Tetrahedron() inside_vector <1, 2, 3> }
#layout { inside Open count 3 tries 1000 macro M }
#layout { inside Closed count 3 tries 1000 into Found macro M }
#debug concat("found ", str(dimension_size(Found, 1), 0, 0), "\n")
