// A layout macro that #undef's its name and declares it as a float: the
// layout goes on calling its macro; afterwards M is the float.
// expect-debug: ^call 0$
// expect-debug: ^call 1$
// expect-debug: ^M = 5$
// expect-no-warning: redefined
#version 3.7;
#macro M(P, N, C, I)
  #debug concat("call ", str(I, 0, 0), "\n")
  #undef M
  #declare M = 5;
#end
#layout { inside sphere { 0, 1 } count 2 macro M }
#debug concat("M = ", str(M, 0, 0), "\n")
