// As cond_stack_if_after_macro.pov, for a #while condition inside a macro.
// expect-error: Parse Error: Expected '\)', # found instead
// expect-error-line: 9
// expect-error-file: cond_stack_while_after_macro\.pov$
#version 3.7;
#macro M(V) V #end
#macro Outer()
  #declare W = M(1);
  #while ((W != 1) #declare B = 1; #end
#end
#for (k, 0, 2) Outer() #end
