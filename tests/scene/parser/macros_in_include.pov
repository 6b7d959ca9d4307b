// Macros defined in an include file and called from the scene, many
// times, calling back into the scene's own macros (patch 0013 keeps the
// include's text; upstream reopens the file at every call).
// expect-debug: ^square 49$
// expect-debug: ^call back 40$
// expect-debug: ^local sum 5050$
// expect-debug: ^loop 1898$
#version 3.7;
#macro Scene_Triple(X) (3*X) #end
#include "parser_macros.inc"
#debug concat("square ", str(Inc_Square(7), 0, 0), "\n")
#debug concat("call back ", str(Inc_Call_Back(5), 0, 0), "\n")
#debug concat("local sum ", str(Inc_Local_Sum(100), 0, 0), "\n")
#declare T = 0;
#for (K, 1, 12)
  #declare T = T + Inc_Square(K) + Inc_Call_Back(K) + Inc_Local_Sum(K);
#end
#debug concat("loop ", str(T, 0, 0), "\n")
