// #alternative: a negative probability in the first #case is an error too.
// expect-exit: nonzero
// expect-error: #alternative: a #case probability must not be negative \(this one is -1\)
// expect-error-line: 7
#version 3.7;
#alternative (0.5)
  #case (-1) #debug "never\n"
  #case (2) #debug "never\n"
#end
