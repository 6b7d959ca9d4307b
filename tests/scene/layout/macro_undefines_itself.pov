// A layout macro that #undef's its own name: the layout goes on calling the
// macro as it was when #layout named it (as a running stock macro runs on),
// and the name is undeclared afterwards.
// expect-debug: ^call 0$
// expect-debug: ^call 1$
// expect-debug: ^call 2$
// expect-debug: ^M undeclared after the layout$
// expect-no-warning: redefined
#version 3.7;
#macro M(P, N, C, I)
  #debug concat("call ", str(I, 0, 0), "\n")
  #undef M
#end
#layout { inside sphere { 0, 1 } count 3 macro M }
#ifndef (M) #debug "M undeclared after the layout\n" #end
