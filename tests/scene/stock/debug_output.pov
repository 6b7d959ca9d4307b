// #debug text reaches the debug stream in order; a message longer than
// POV-Ray's 80-column wrap is matched whole.
// expect-debug: ^first line$
// expect-debug: ^second 2 third$
// expect-debug: ^vector 1\.000, 2\.000, 3\.000$
// expect-debug: ^a long message of more than eighty columns .* wraps into one logical line ok$
// expect-no-debug: never printed
// expect-warning: No objects in scene
#version 3.7;
global_settings { assumed_gamma 1 }
#debug "first line\n"
#debug concat("second ", str(2, 0, 0), " third\n")
#debug concat("vector ", vstr(3, <1, 2, 3>, ", ", 0, 3), "\n")
#debug "a long message of more than eighty columns that POV-Ray's text stream buffer wraps into one logical line ok\n"
#if (0)
  #debug "never printed\n"
#end
