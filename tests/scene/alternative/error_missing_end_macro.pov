// #alternative: a macro whose #alternative lacks its #end swallows the
// macro's own #end; the file then ends without one.
// expect-exit: nonzero
// expect-error: #end expected
// expect-error-line: 12
#version 3.7;
#macro Pick(V)
  #alternative (V)
    #case (0.5) #declare A = 1;
    #case (0.5) #declare A = 2;
#end
Pick(0.3)
