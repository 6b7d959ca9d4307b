// #layout on_surface of a mesh without inside_vector: the normals cannot be
// told outward, so a warning says so (and how to fix it); with an
// inside_vector there is no warning.
// expect-warning: warning_on_surface_mesh_without_inside_vector\.pov' line 15: Parse Warning: #layout: on_surface of a mesh without inside_vector: POV-Ray cannot tell its inside, so each Normal faces the side its ray came from, inward as often as not; give a closed mesh an inside_vector for outward normals\.
// expect-no-warning: line 16: Parse Warning: #layout: on_surface of a mesh
#version 3.7;
#macro M(P) #end
#macro Tetrahedron()
  triangle { <0,0,0>, <1,0,0>, <0,1,0> } triangle { <0,0,0>, <0,0,1>, <1,0,0> }
  triangle { <0,0,0>, <0,1,0>, <0,0,1> } triangle { <1,0,0>, <0,1,0>, <0,0,1> }
#end
#declare Open = mesh { Tetrahedron() }
#declare Closed = mesh { Tetrahedron() inside_vector <1, 2, 3> }
// the first layout warns, the second does not
#layout { on_surface Open count 3 macro M }
#layout { on_surface Closed count 3 macro M }
