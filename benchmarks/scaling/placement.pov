// One #layout with an empty macro, run R times, for benchmarks/scaling/run.sh:
// N points by placement P on a sphere of radius 1.5 (the Blender comparison's
// object), or on a height field for on_top. The layout's summary line at the
// end of the parse gives the time of all R runs.
//   Declare=N=100000 Declare=P=0 Declare=R=10
//     P: 0 inside, 1 on_top, 2 on_surface uniform, 3 chord, 4 probe
#version 3.7;
#ifndef (N) #declare N = 1000; #end
#ifndef (P) #declare P = 0; #end
#ifndef (R) #declare R = 2; #end
#macro Mark(Point) #end
#declare Ball = sphere { 0, 1.5 }
#declare Ground = height_field { function 64, 64 { 0.5 + 0.3*sin(8*x)*cos(8*y) } scale <4, 1, 4> }
#macro Run(Seed)
#switch (P)
  #case (0) #layout { inside Ball count N seed Seed macro Mark } #break
  #case (1) #layout { on_top Ground count N seed Seed macro Mark } #break
  #case (2) #layout { on_surface Ball uniform count N seed Seed macro Mark } #break
  #case (3) #layout { on_surface Ball chord count N seed Seed macro Mark } #break
  #case (4) #layout { on_surface Ball probe count N seed Seed macro Mark } #break
#end
#end
#for (I, 1, R) Run(I) #end
