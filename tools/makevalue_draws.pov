// Writes 100 000 heights drawn by makevalue() from the paper's gaussian
// example density (centre 170 cm, dispersion 30 cm) to makevalue-draws.txt,
// one per line, for tools/plot_density_figures.py (Figures 1 and 2 of
// docs/makevalue-and-alternative.md). Fixed seed: the figure is reproducible.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare gaussian_density = array[9]
    {0.0, 0.1, 0.5, 0.9, 1.0, 0.9, 0.5, 0.1, 0.0}
#declare random_stream = seed(1234);
#ifndef (Draws) #declare Draws = 100000; #end
#fopen Out "makevalue-draws.txt" write
#for (I, 1, Draws)
  #declare height = makevalue(gaussian_density, 170.0, 30.0, random_stream);
  #write (Out, str(height, 0, 6), "\n")
#end
#fclose Out
#debug concat("makevalue_draws: wrote ", str(Draws, 0, 0), " heights\n")
