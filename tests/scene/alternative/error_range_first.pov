// #alternative: #range as the first clause is the same error.
// expect-exit: nonzero
// expect-error: #range is not allowed in #alternative
// expect-error-line: 7
#version 3.7;
#alternative (0.7)
  #range (0, 1) #debug "branch 1\n"
#end
