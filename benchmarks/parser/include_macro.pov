// N calls of a macro defined in an include file (a macro library).
#version 3.7;
#ifndef (N) #declare N = 100000; #end
#include "include_macro.inc"
#for (I, 1, N)
  Library_Mark(<I, 0, 0>)
#end
