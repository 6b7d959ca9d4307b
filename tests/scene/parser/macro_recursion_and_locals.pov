// Macro calls keep their semantics with the text in memory and the
// symbol tables reused (patches 0013, 0014): recursion, #local shadowing a
// global and an outer call's local, #declare from inside a macro, #undef of
// a local uncovering the global, and a loop calling a macro 3000 times
// (every table goes back to the pool and is taken again).
// The macros are defined far (more than 512 bytes, upstream's buffer) from
// where they are called, so each call seeks outside any buffer.
// expect-debug: ^factorial 3628800$
// expect-debug: ^depth 40 sum 820$
// expect-debug: ^shadow inner 3 outer 2 global 1$
// expect-debug: ^after the calls V 1 Counter 3$
// expect-debug: ^undef uncovers the global: 1$
// expect-debug: ^loop sum 4498500$
#version 3.7;
#declare V = 1;
#declare Counter = 0;
#macro Factorial(N) #if (N <= 1) 1 #else N * Factorial(N - 1) #end #end
// Each level has its own local Sum: levels do not see each other's.
#macro Depth_Sum(N)
  #local Sum = N;
  #if (N > 1) #local Sum = Sum + Depth_Sum(N - 1); #end
  Sum
#end
#macro Inner()
  #local V = 3;
  #declare Counter = Counter + 1;
  V
#end
#macro Outer()
  #local V = 2;
  #local I = Inner();
  #declare Counter = Counter + 1;
  #debug concat("shadow inner ", str(I, 0, 0), " outer ", str(V, 0, 0), " global ")
  #declare Counter = Counter + 1;
#end
#macro Undef_Local()
  #local V = 5;
  #undef V
  V
#end
#macro Twice(X) (2*X) #end
//----------------------------------------------------------------------
// Padding so that the calls below lie more than 512 bytes from the
// macros above: upstream reads through a 512-byte buffer, and a seek
// outside it is a real seek in the file.
//----------------------------------------------------------------------
//----------------------------------------------------------------------
//----------------------------------------------------------------------
#debug concat("factorial ", str(Factorial(10), 0, 0), "\n")
#debug concat("depth 40 sum ", str(Depth_Sum(40), 0, 0), "\n")
Outer()
#debug concat(str(V, 0, 0), "\n")
#debug concat("after the calls V ", str(V, 0, 0), " Counter ", str(Counter, 0, 0), "\n")
#debug concat("undef uncovers the global: ", str(Undef_Local(), 0, 0), "\n")
#declare Total = 0;
#for (K, 0, 2999)
  #declare Total = Total + Twice(K)/2 + Twice(0);
#end
#debug concat("loop sum ", str(Total, 0, 0), "\n")
