// massscene.inc -- ready-made densities for makevalue() (mass-scene POV-Ray).
//
//   #include "massscene.inc"
//   #declare Height = makevalue(MS_Gaussian_Density, 1.70, 0.30, Stream);
//
// A density is an array of ordinates at equidistant abscissae spanning
// [CENTRE - DISPERSION, CENTRE + DISPERSION]; it need not be normalised.
#ifndef (MASSSCENE_INC_TEMP)
#declare MASSSCENE_INC_TEMP = version;
#version 3.7;

// Every value in the range equally likely.
#declare MS_Constant_Density = array[2] {1.0, 1.0}
// The paper's gaussian-like bell (sections 3.1, Figure 1).
#declare MS_Gaussian_Density = array[9] {0.0, 0.1, 0.5, 0.9, 1.0, 0.9, 0.5, 0.1, 0.0}
// Triangular: most values near the centre, none at the ends.
#declare MS_Triangle_Density = array[3] {0.0, 1.0, 0.0}
// More large values than small ones ("a few small persons and a lot of tall ones").
#declare MS_Rising_Density = array[2] {0.0, 1.0}
// More small values than large ones.
#declare MS_Falling_Density = array[2] {1.0, 0.0}
// Two groups: values cluster a third of the way in from either end.
#declare MS_Bimodal_Density = array[7] {0.0, 1.0, 0.4, 0.1, 0.4, 1.0, 0.0}

#version MASSSCENE_INC_TEMP;
#undef MASSSCENE_INC_TEMP
#end
