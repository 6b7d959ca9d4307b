// Shared by the three loops, so they differ only in the call they time:
// the paper's 9-ordinate gaussian, a 10 000-ordinate density, a stream.
#declare Calls = 1000000;
#declare gaussian_density = array[9] {0.0, 0.1, 0.5, 0.9, 1.0, 0.9, 0.5, 0.1, 0.0}
#declare Large_Size = 10000;
#declare large_density = array[Large_Size];
#for (I, 0, Large_Size - 1)
  #declare large_density[I] = 1 + sin(I * 0.01) * 0.5 + mod(I, 7) * 0.1;
#end
#declare random_stream = seed(1234);
#declare Sum = 0;
