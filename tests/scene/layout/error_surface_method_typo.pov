// #layout error: a misspelt surface method lists the methods as well as the keywords.
// expect-exit: nonzero
// expect-error: error_surface_method_typo\.pov' line 6: Parse Error: #layout: unexpected 'unifrom' after 'on_surface OBJECT'; expected a method \(uniform, chord or probe\) or count, min_distance, tries, seed, stream, into, macro\.
#version 3.7;
#macro M(P) #end
#layout { on_surface sphere { 0, 1 } unifrom count 3 macro M }
