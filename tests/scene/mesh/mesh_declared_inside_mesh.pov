// A mesh declared while another mesh is being parsed (here from a macro
// called inside the outer block, as a #layout macro would be) has its own
// vertex tables: the outer mesh still finds its shared vertices afterwards.
// Upstream's tables belonged to the class: the inner mesh freed them under
// the outer one, and Debian's povray 3.7.0.10 dies of a segmentation fault.
// expect-debug: ^inner <5\.0, 5\.0, 5\.0> <6\.0, 6\.0, 5\.0>$
// expect-debug: ^outer <0\.0, 0\.0, 0\.0> <3\.0, 2\.0, 1\.0>$
// expect-debug: ^outer's shared vertex kept: 9e-11$
#version 3.7;
global_settings { assumed_gamma 1 }
#macro Declare_Inner()
  #declare Inner = mesh { triangle { <5, 5, 5>, <6, 5, 5>, <5, 6, 5> } triangle { <6, 5, 5>, <6, 6, 5>, <5, 6, 5> } }
#end
#declare Outer = mesh {
  triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }
  Declare_Inner()
  triangle { <1, 0, 0>, <3, 2, 0>, <0, 1, 1> }
}
// A vertex within EPSILON of a kept one merges with it; upstream's rule.
#declare Merged = mesh {
  triangle { <9e-11, 0, 0>, <1, 0, 0>, <1, 1, 0> }
  Declare_Inner()
  triangle { <0, 0, 0>, <1, 1, 0>, <1, 0, 1> }
}
#debug concat("inner <", vstr(3, min_extent(Inner), ", ", 0, 1), "> <", vstr(3, max_extent(Inner), ", ", 0, 1), ">\n")
#debug concat("outer <", vstr(3, min_extent(Outer), ", ", 0, 1), "> <", vstr(3, max_extent(Outer), ", ", 0, 1), ">\n")
#debug concat("outer's shared vertex kept: ", str(min_extent(Merged).x*1e11, 0, 0), "e-11\n")
