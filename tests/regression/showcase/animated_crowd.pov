// Regression version of scenes/animated_crowd.pov: one frame of the
// animation, at clock 0.6 (when some walkers have left the picture).
// Rendered at 160x100 without antialiasing; reference in reference/animated_crowd.png.
// Needs the repository's root directory (for scenes/), include/ and POV-Ray's
// include directory as library paths (see run_showcase.py here).
// povray-options: +W160 +H100 +K0.6
#version 3.7;
#include "scenes/animated_crowd.pov"
