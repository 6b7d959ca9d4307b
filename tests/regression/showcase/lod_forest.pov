// Regression version of scenes/lod_forest.pov: the scene itself, with trees at
// rate 0.04 instead of 0.158 (about 12 500 instead of 50 000: parse time).
// Rendered at 160x100 without antialiasing; reference in reference/lod_forest.png.
// Needs the repository's root directory (for scenes/), include/ and POV-Ray's
// include directory as library paths (see run_showcase.py here).
// povray-options: +W160 +H100
#version 3.7;
#declare RATE = 0.04;
#include "scenes/lod_forest.pov"
