// #while and #for bodies that #include a file on every pass, and a
// macro file rewritten and included again: the second include's macro is
// the one called (patch 0013 keeps each file's latest text).
// expect-debug: ^while passes 6 total 21$
// expect-debug: ^for passes 4 total 34$
// expect-debug: ^rewritten macro 1 then 2$
#version 3.7;
#declare Passes = 0;
#declare Total = 0;
#declare Step = 1;
#while (Step <= 6)
  #include "while_step.inc"
  #declare Step = Step + 1;
#end
#debug concat("while passes ", str(Passes, 0, 0), " total ", str(Total, 0, 0), "\n")
#declare Passes = 0;
#for (Step, 7, 10)
  #include "while_step.inc"
#end
#debug concat("for passes ", str(Passes, 0, 0), " total ", str(Total - 21, 0, 0), "\n")
#fopen F "while_with_include_macro.inc" write
#write (F, "#macro Rewritten() 1 #end\n")
#fclose F
#include "while_with_include_macro.inc"
#declare First = Rewritten();
#fopen F "while_with_include_macro.inc" write
#write (F, "// now longer, and the macro is further in\n#macro Rewritten() 2 #end\n")
#fclose F
#include "while_with_include_macro.inc"
#debug concat("rewritten macro ", str(First, 0, 0), " then ", str(Rewritten(), 0, 0), "\n")
