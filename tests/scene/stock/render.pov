// A scene that renders (8x8, no file written) and exits cleanly.
// expect-exit: 0
// expect-no-warning: .
// expect-debug: ^parsed$
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -4> look_at 0 }
light_source { <5, 5, -5>, rgb 1 }
sphere { 0, 1 pigment { rgb <1, 0, 0> } }
#debug "parsed\n"
