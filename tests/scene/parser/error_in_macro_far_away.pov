// A parse error in a macro body more than 512 bytes before the call (a
// seek outside upstream's buffer) is reported at the body's line.
// expect-error: Parse Error: Cannot assign uninitialized identifier
// expect-error-file: error_in_macro_far_away\.pov$
// expect-error-line: 10
// expect-debug: ^call 1 fine$
#version 3.7;
#macro Maybe_Broken(Break)
  #if (Break)
    #local Q = Not_Declared;
  #end
  1
#end
//----------------------------------------------------------------------
//----------------------------------------------------------------------
//----------------------------------------------------------------------
//----------------------------------------------------------------------
//----------------------------------------------------------------------
//----------------------------------------------------------------------
//----------------------------------------------------------------------
#if (Maybe_Broken(false) = 1) #debug "call 1 fine\n" #end
#declare X = Maybe_Broken(true);
