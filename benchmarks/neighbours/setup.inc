// Shared by the loops, so they differ only in the call they time:
// 1 000 000 points uniform in a 100-unit cube.
#declare Calls = 1000000;
#declare N = 1000000;
#declare P = array[N];
#declare S = seed(1234);
#for (I, 0, N - 1)
  #declare P[I] = <rand(S), rand(S), rand(S)> * 100;
#end
#declare Sum = 0;
