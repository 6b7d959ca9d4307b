// Regression version of scenes/dwarves_stalagmites.pov: the scene itself, with all stalagmites and dwarves.
// Rendered at 160x100 without antialiasing; reference in reference/dwarves_stalagmites.png.
// Needs the repository's root directory (for scenes/) and POV-Ray's include
// directory as library paths (see run_showcase.py here).
// povray-options: +W160 +H100
#version 3.7;
#declare JITTER = 0;   // deterministic soft shadows

#include "scenes/dwarves_stalagmites.pov"
