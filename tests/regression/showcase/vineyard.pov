// Regression version of scenes/vineyard.pov: the scene itself, with all its vines and leaves.
// Rendered at 160x100 without antialiasing; reference in reference/vineyard.png.
// Needs the repository's root directory (for scenes/) and POV-Ray's include
// directory as library paths (see run_showcase.py here).
// povray-options: +W160 +H100
#version 3.7;
#declare JITTER = 0;   // deterministic soft shadows
#include "scenes/vineyard.pov"
