// A parse error inside the body of a macro defined in an include file
// names the include and the line in the macro's body, not the call.
// expect-error: Parse Error: Expected 'numeric expression', ; found instead
// expect-error-file: parser_macros\.inc$
// expect-error-line: 19
// expect-debug: ^before the call$
#version 3.7;
#macro Scene_Triple(X) (3*X) #end
#include "parser_macros.inc"
#declare Fine = Inc_Square(3);
#debug "before the call\n"
#declare Bad = Inc_Broken(2);
