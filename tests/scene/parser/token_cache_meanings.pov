// Tokens of a macro body and of loop bodies are replayed from the token
// cache (patch 0017); what each identifier means must be found anew on
// every call and pass: a global redeclared between calls, a parameter
// shadowing a global, an identifier defined, undefined, then a vector, an
// array element by a loop index, a macro redefined between calls, and a
// macro file rewritten with text of the same length (the same offsets).
// expect-debug: ^call 1: X=1 Y undefined$
// expect-debug: ^call 2: X=10 Y=5$
// expect-debug: ^call 3: X=100 Y undefined$
// expect-debug: ^call 4: X=<1,2,3> Y undefined$
// expect-debug: ^shadow 7 then global 3$
// expect-debug: ^elements 2 4 8 16$
// expect-debug: ^F gives 10 10 20 20$
// expect-debug: ^file macro 1 1 1 then 2 2 2$
#version 3.7;
#macro Show(Call)
  #local Text = concat("call ", str(Call, 0, 0), ": X=");
  #if (Call < 4)
    #local Text = concat(Text, str(X, 0, 0));
  #else
    #local Text = concat(Text, "<", vstr(3, X, ",", 0, 0), ">");
  #end
  #ifdef (Y)
    #local Text = concat(Text, " Y=", str(Y, 0, 0));
  #else
    #local Text = concat(Text, " Y undefined");
  #end
  #debug concat(Text, "\n")
#end
#declare X = 1;
Show(1)
#declare X = 10;
#declare Y = 5;
Show(2)
#undef Y
#declare X = 100;
Show(3)
#undef X
#declare X = <1, 2, 3>;
Show(4)

#declare G = 3;
#macro Shadowed(G) G #end
#macro Global() G #end
#debug concat("shadow ", str(Shadowed(7), 0, 0), " then global ", str(Global(), 0, 0), "\n")

#declare A = array[4] {2, 4, 8, 16}
#declare Text = "elements";
#for (I, 0, 3)
  #declare Text = concat(Text, " ", str(A[I], 0, 0));
#end
#debug concat(Text, "\n")

#macro F() 10 #end
#declare Text = "F gives";
#declare I = 0;
#while (I < 4)
  #if (I = 2)
    #undef F
    #macro F() 20 #end
  #end
  #declare Text = concat(Text, " ", str(F(), 0, 0));
  #declare I = I + 1;
#end
#debug concat(Text, "\n")

#macro Write_Macro_File(Value)
  #fopen File "token_cache_rewritten.inc" write
  #write (File, "#macro From_File() ", Value, " #end\n")
  #fclose File
#end
Write_Macro_File("1")
#include "token_cache_rewritten.inc"
#declare Text = "file macro";
#for (K, 1, 3) #declare Text = concat(Text, " ", str(From_File(), 0, 0)); #end
Write_Macro_File("2")
#include "token_cache_rewritten.inc"
#declare Text = concat(Text, " then");
#for (K, 1, 3) #declare Text = concat(Text, " ", str(From_File(), 0, 0)); #end
#debug concat(Text, "\n")
