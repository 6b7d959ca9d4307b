// The macro include_macro.pov calls, in a file of its own as a macro
// library is: upstream opens this file again at every call.
//----------------------------------------------------------------------
// (a library's other macros would be here)
//----------------------------------------------------------------------
#macro Library_Mark(P) #local Q = P + <0, 0.1, 0>; #end
