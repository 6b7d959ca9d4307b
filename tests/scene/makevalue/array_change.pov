// makevalue() honours an array changed between calls (its cumulative table
// is cached, so every way of changing the array must reach the cache):
// element writes by #declare mid-loop, a whole new array under the same
// name, #local arrays of successive macro calls (which may reuse the same
// memory), and an array grown by redeclaring it larger. Every call is
// compared against the closed form for the contents at that moment.
// expect-exit: 0
// expect-debug: ^RESULT makevalue-array-change checks=5 failed=0$
#version 3.7;
global_settings { assumed_gamma 1 }
#include "checks.inc"

// {1, 0}: C - D + 2 D (1 - sqrt(1 - u)); {0, 1}: C - D + 2 D sqrt(u); on [0, 1].
#macro Falling(U) (1 - sqrt(1 - U)) #end
#macro Rising(U) sqrt(U) #end

// Element writes mid-loop: {1, 0} for 50 calls, {0, 1} for 50, then back.
#declare A = array[2] {1, 0}
#declare S = seed(31);
#declare T = seed(31);
#declare Bad = 0;
#for (I, 0, 149)
  #if (I = 50)
    #declare A[0] = 0;
    #declare A[1] = 1;
  #end
  #if (I = 100)
    #declare A[0] = 1;
    #declare A[1] = 0;
  #end
  #declare V = makevalue(A, 0.5, 0.5, S);
  #declare U = rand(T);
  #declare W = ((I >= 50 & I < 100) ? Rising(U) : Falling(U));
  #if (abs(V - W) > 1e-12) #declare Bad = Bad + 1; #end
#end
Check(concat("element writes honoured: ", str(Bad, 0, 0), " of 150 calls wrong"), (Bad = 0))

// Changing only one element (the other stays): {1, 1} -> {1, 0}... -> {0, 1}.
#declare A = array[2] {1, 1}
#declare S = seed(32);
#declare T = seed(32);
#declare Bad = 0;
#for (I, 0, 29)
  #if (I = 10) #declare A[1] = 0; #end
  #if (I = 20) #declare A[1] = 1; #declare A[0] = 0; #end
  #declare V = makevalue(A, 0.5, 0.5, S);
  #declare U = rand(T);
  #declare W = (I < 10 ? U : (I < 20 ? Falling(U) : Rising(U)));
  #if (abs(V - W) > 1e-12) #declare Bad = Bad + 1; #end
#end
Check(concat("single-element writes honoured: ", str(Bad, 0, 0), " of 30 calls wrong"), (Bad = 0))

// A new array under the same name.
#declare S = seed(33);
#declare T = seed(33);
#declare Bad = 0;
#for (I, 0, 19)
  #if (mod(I, 2) = 0)
    #declare B = array[2] {1, 0}
  #else
    #declare B = array[2] {0, 1}
  #end
  #declare V = makevalue(B, 0.5, 0.5, S);
  #declare U = rand(T);
  #declare W = (mod(I, 2) = 0 ? Falling(U) : Rising(U));
  #if (abs(V - W) > 1e-12) #declare Bad = Bad + 1; #end
#end
Check(concat("redeclared array honoured: ", str(Bad, 0, 0), " of 20 calls wrong"), (Bad = 0))

// #local arrays in successive macro calls.
#macro Draw_From(Rising_Density, S)
  #if (Rising_Density)
    #local L = array[2] {0, 1}
  #else
    #local L = array[2] {1, 0}
  #end
  makevalue(L, 0.5, 0.5, S)
#end
#declare S = seed(34);
#declare T = seed(34);
#declare Bad = 0;
#for (I, 0, 19)
  #declare V = Draw_From((mod(I, 3) = 0), S);
  #declare U = rand(T);
  #declare W = (mod(I, 3) = 0 ? Rising(U) : Falling(U));
  #if (abs(V - W) > 1e-12) #declare Bad = Bad + 1; #end
#end
Check(concat("macro-local arrays honoured: ", str(Bad, 0, 0), " of 20 calls wrong"), (Bad = 0))

// Redeclared with another size: {1, 0} on [0, 1], then {0, 0, 1} (density
// rising on [0.5, 1] only: F^-1(u) = 0.5 + 0.5 sqrt(u)).
#declare S = seed(35);
#declare T = seed(35);
#declare C = array[2] {1, 0}
#declare V1 = makevalue(C, 0.5, 0.5, S);
#declare U1 = rand(T);
#declare C = array[3] {0, 0, 1}
#declare V2 = makevalue(C, 0.5, 0.5, S);
#declare U2 = rand(T);
Check("array resized between calls", (abs(V1 - Falling(U1)) <= 1e-12 & abs(V2 - (0.5 + 0.5 * sqrt(U2))) <= 1e-12))

Check_Report("makevalue-array-change")
