// #layout error: the placement names an identifier that was never declared.
// expect-exit: nonzero
// expect-error: error_undeclared_object\.pov' line 7: Parse Error: #layout: 'Nothing' is undeclared; the placement needs an object \(an object identifier or an object statement\)\.
#version 3.7;
#macro M(P) #end
#declare Ground = box { 0, 1 }
#layout { on_top Nothing count 3 macro M }
