// Regression version of scenes/park.pov: the scene itself, with grass at rate 40 instead of 160 (parse time).
// Rendered at 160x100 without antialiasing; reference in reference/park.png.
// Needs the repository's root directory (for scenes/) and POV-Ray's include
// directory as library paths (see run_showcase.py here).
// povray-options: +W160 +H100
#version 3.7;
#declare JITTER = 0;   // deterministic soft shadows
#declare RATE = 40;
#include "scenes/park.pov"
