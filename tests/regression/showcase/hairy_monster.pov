// Regression version of scenes/hairy_monster.pov: the scene itself, with 12 000 instead of 45 000 hairs (parse time).
// Rendered at 160x100 without antialiasing; reference in reference/hairy_monster.png.
// Needs the repository's root directory (for scenes/) and POV-Ray's include
// directory as library paths (see run_showcase.py here).
// povray-options: +W160 +H100
#version 3.7;
#declare JITTER = 0;   // deterministic soft shadows
#declare COUNT = 12000;
#include "scenes/hairy_monster.pov"
