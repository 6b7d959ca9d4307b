// Regression version of scenes/soap_bubbles.pov: the scene itself.
// Rendered at 160x100 without antialiasing; reference in reference/soap_bubbles.png.
// Needs the repository's root directory (for scenes/) and POV-Ray's include
// directory as library paths (see run_showcase.py here).
// povray-options: +W160 +H100
#version 3.7;
#include "scenes/soap_bubbles.pov"
