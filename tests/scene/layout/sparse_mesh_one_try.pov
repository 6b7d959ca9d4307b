// on_surface uniform on a mesh samples its triangles by area (docs/layout.md,
// "Sparse objects"): one try per point however little of its box the mesh
// fills, here 300 small triangles scattered in a box of side 10, of two
// sizes: 200 of area 0.005, 100 of area 0.02, so the large ones hold 2/3
// of the area.
// expect-exit: 0
// expect-debug: placed 3000 of 3000 points in 3000 tries
// expect-debug: mesh large triangles k=\d+ n=3000 .* PASS$
// expect-warning: on_surface of a mesh without inside_vector
#version 3.7;
#include "layout_check.inc"

#declare R = seed(5);
#declare Shards = mesh {
  #for (I, 0, 299)
    #local P = <rand(R), rand(R), rand(R)> * 10;
    #if (I < 200) triangle { P, P + <0.1, 0, 0>, P + <0, 0.1, 0> }   // area 0.005
    #else         triangle { P, P + <0.2, 0, 0>, P + <0, 0.2, 0> }   // area 0.02
    #end
  #end
}
// Large: a leg of 0.2, told by the triangle's size at the point: the point
// is within 0.2 of a large triangle's corner and no small one is that near.
#declare Large = 0;
#macro Tally(P, N)
  #declare Large = Large + (abs(N.z) > 0.99 & Is_Large(P));
#end
#declare Corners = array[300]
#declare R = seed(5);
#for (I, 0, 299) #declare Corners[I] = <rand(R), rand(R), rand(R)> * 10; #end
#macro Is_Large(P)
  #local Found = false;
  #for (I, 200, 299)
    #local D = P - Corners[I];
    #if (abs(D.z) < 1e-6 & D.x > -1e-6 & D.y > -1e-6 & D.x + D.y < 0.2 + 1e-6) #local Found = true; #end
  #end
  Found
#end
#layout { on_surface Shards uniform count 3000 seed 14 macro Tally }
Check_Share("mesh large triangles", Large, 3000, 2/3)
