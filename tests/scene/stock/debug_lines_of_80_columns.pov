// The unwrapping of POV-Ray's 80-column text streams (tests/tools/povrun.py)
// keeps a message of exactly 80 columns apart from the next one, and joins
// the pieces of longer ones, cut at a space or, with none near column 80,
// at column 80.
// expect-debug: ^eighty columns exactly, the layout summary's case: ends in spaces and digits 1 s$
// expect-debug: ^next message$
// expect-debug: ^xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx$
// expect-debug: ^yyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyy zzzzzzzzzzzzzzzzzzzw$
// expect-debug: ^last message$
// expect-warning: No objects in scene
#version 3.7;
global_settings { assumed_gamma 1 }
#debug "eighty columns exactly, the layout summary's case: ends in spaces and digits 1 s\n"
#debug "next message\n"
#debug "xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx\n"
#debug "yyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyy zzzzzzzzzzzzzzzzzzzw\n"
#debug "last message\n"
