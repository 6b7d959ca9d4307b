// #alternative: a negative #case probability is a parse error at its line,
// even when an earlier branch has already been chosen.
// expect-exit: nonzero
// expect-error: #alternative: a #case probability must not be negative \(this one is -0\.1\)
// expect-error-line: 9
#version 3.7;
#alternative (0.2)
  #case (0.6) #debug "branch 1\n"
  #case (-0.1) #debug "branch 2\n"
  #case (0.5) #debug "branch 3\n"
#end
