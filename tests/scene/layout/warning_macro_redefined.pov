// A layout macro that redefines itself with six parameters: a warning at the
// #layout's line says the layout keeps calling the macro it named (once, not
// per call), and the layout places all its points.
// expect-warning: warning_macro_redefined\.pov' line 13: Parse Warning: #layout: macro 'M' was redefined while the layout ran \(now 6 parameters, was 4\); the layout goes on calling it as it was when #layout named it\.
// expect-debug: ^call 0$
// expect-debug: ^call 2$
// expect-debug: ^placed 3$
#version 3.7;
#macro M(P, N, C, I)
  #debug concat("call ", str(I, 0, 0), "\n")
  #macro M(A, B, C, D, E, F) #end
#end
#layout { inside sphere { 0, 1 } count 3 into Points macro M }
#debug concat("placed ", str(dimension_size(Points, 1), 0, 0), "\n")
