// #layout error: a macro that runs a #layout calling itself nests without
// end; the error names the macro (instead of upstream's "Too many nested
// symbol tables") and leaks nothing.
// expect-exit: nonzero
// expect-error: error_recursive_layout\.pov' line 7: Parse Error: #layout: layouts and macros nested too deep \([0-9]+ levels\); does the macro 'M' run a #layout that calls it again without end\?
#version 3.7;
#macro M(P) #layout { inside sphere { P, 0.1 } count 1 macro M } #end
#layout { inside sphere { 0, 1 } count 1 macro M }
