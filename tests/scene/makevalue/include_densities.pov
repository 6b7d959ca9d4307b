// massscene.inc: its densities work with makevalue and stay in range.
// expect-debug: ^densities ok$
#version 3.7;
#include "massscene.inc"
#declare S = seed(5);
#declare Ok = true;
#for (I, 1, 1000)
  #declare G = makevalue(MS_Gaussian_Density, 170, 30, S);
  #declare B = makevalue(MS_Bimodal_Density, 0, 1, S);
  #declare R = makevalue(MS_Rising_Density, 10, 2, S);
  #if (G < 140 | G > 200 | B < -1 | B > 1 | R < 8 | R > 12) #declare Ok = false; #end
#end
#declare T = makevalue(MS_Triangle_Density, 0, 1, S) + makevalue(MS_Constant_Density, 0, 1, S)
           + makevalue(MS_Falling_Density, 0, 1, S);
#if (Ok) #debug "densities ok\n" #else #debug "densities out of range\n" #end
