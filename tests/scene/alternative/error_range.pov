// #alternative: #range has no meaning here; it is a parse error at its line.
// expect-exit: nonzero
// expect-error: #range is not allowed in #alternative
// expect-error-line: 8
#version 3.7;
#alternative (0.7)
  #case (0.5) #debug "branch 1\n"
  #range (0.5, 1) #debug "branch 2\n"
#end
