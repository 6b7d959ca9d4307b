// #layout error: the file ends inside the #layout block, before its '}'.
// expect-exit: nonzero
// expect-error: #layout: the end of the file came before the '}' closing the block
#version 3.7;
#macro M(P) #end
#layout { inside sphere { 0, 1 } count 5 macro M
