// #alternative: when VALUE = C_n the parser goes back to the last #case, so
// that #case and the #end must be in one file; here the #case comes from an
// #include and the #end is in this file.
// expect-exit: nonzero
// expect-error: #alternative: the last #case and its #end must be in the same file
// expect-error-line: 10
#version 3.7;
#alternative (1)
  #include "cases_include.inc"
#end
