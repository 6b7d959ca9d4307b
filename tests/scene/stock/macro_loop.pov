// Macros, #while loops and arrays evaluate as in stock POV-Ray 3.7.
// expect-debug: ^sum 55$
// expect-debug: ^factorial 720$
// expect-debug: ^array c,b,a$
#version 3.7;
#macro Factorial(N) #if (N <= 1) 1 #else N * Factorial(N - 1) #end #end
#declare Sum = 0;
#declare I = 1;
#while (I <= 10)
  #declare Sum = Sum + I;
  #declare I = I + 1;
#end
#debug concat("sum ", str(Sum, 0, 0), "\n")
#debug concat("factorial ", str(Factorial(6), 0, 0), "\n")
#declare Names = array[3] {"a", "b", "c"}
#debug concat("array ", Names[2], ",", Names[1], ",", Names[0], "\n")
