// A syntax error is reported with POV-Ray's message and the line it is on.
// expect-error: Parse Error: Expected 'numeric expression', undeclared identifier 'Undefined_Radius' found instead
// expect-error-line: 9
// expect-error-file: parse_error_line\.pov$
// expect-debug: ^before the error$
// expect-no-debug: after the error
#version 3.7;
#debug "before the error\n"
sphere { 0, Undefined_Radius }
#debug "after the error\n"
