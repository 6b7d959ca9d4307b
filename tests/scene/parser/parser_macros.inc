// Macros for macros_in_include.pov and error_in_included_macro.pov,
// defined in an include file, which upstream opens anew at every call from
// another file and which patch 0013 keeps in memory.
//----------------------------------------------------------------------
//----------------------------------------------------------------------
//----------------------------------------------------------------------
//----------------------------------------------------------------------
//----------------------------------------------------------------------
#macro Inc_Square(X) (X*X) #end
// Calls a macro of the scene that includes this file.
#macro Inc_Call_Back(X) Scene_Triple(X) + Inc_Square(X) #end
#macro Inc_Local_Sum(N)
  #local S = 0;
  #for (J, 1, N) #local S = S + J; #end
  S
#end
#macro Inc_Broken(X)
  #local Y = X;
  #local Z = Y +;
  Z
#end
