// A '#' inside an #if condition, in a loop, after a macro call: a parse
// error, not the segmentation fault of stock 3.7.0.10 (patch 0007: the
// #if's new Cond_Stack entry read the type the macro call left in it).
// expect-error: Parse Error: Expected '\)', # found instead
// expect-error-line: 13
// expect-error-file: cond_stack_if_after_macro\.pov$
// expect-debug: ^k=0$
// expect-no-debug: ^k=1$
#version 3.7;
#macro M(V) V #end
#for (k, 0, 2)
  #declare W = M(1); #debug concat("k=", str(k, 0, 0), "\n")
  #if ((W != 1) #declare B = 1; #end
#end
