// As cond_stack_if_after_macro.pov, for the value of a #switch.
// expect-error: Parse Error: Expected '\)', # found instead
// expect-error-line: 9
// expect-error-file: cond_stack_switch_value_after_macro\.pov$
#version 3.7;
#macro M(V) V #end
#for (k, 0, 2)
  #declare W = M(1);
  #switch ((W) #declare B = 1;
    #case (1) #break
  #end
#end
