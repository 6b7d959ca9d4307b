// nearest() and count_within() against a brute-force scan written in SDL, on
// random arrays of 1 to 100 000 points: every K at small sizes, K = size,
// queries at the array's own points (nearest(P, P[I]) is I) and elsewhere,
// R = 0 and R around the typical spacing; ties to the lower index on a
// lattice with duplicates; an index dropped when an element is written.
// expect-debug: size 1 PASS$
// expect-debug: size 2 PASS$
// expect-debug: size 7 PASS$
// expect-debug: size 100 PASS$
// expect-debug: size 1000 PASS$
// expect-debug: size 100000 PASS$
// expect-debug: own points PASS$
// expect-debug: lattice ties PASS$
// expect-debug: r zero PASS$
// expect-debug: element written PASS$
// expect-debug: redeclared array PASS$
#version 3.7;

#macro Check(Name, Ok)
  #debug concat(Name, #if (Ok) " PASS\n" #else " FAIL\n" #end)
#end

// The K-th nearest by a scan: K passes of "the least (distance, index)
// above the previous one".
#macro Scan_Nearest(A, Q, K)
  #local Prev_D = -1;
  #local Prev_I = -1;
  #for (Pass, 1, K)
    #local Best_D = 1e300;
    #local Best_I = -1;
    #for (J, 0, dimension_size(A, 1) - 1)
      #local D = vdot(A[J] - Q, A[J] - Q);
      #if ((D > Prev_D | (D = Prev_D & J > Prev_I)) & (D < Best_D | (D = Best_D & J < Best_I)))
        #local Best_D = D;
        #local Best_I = J;
      #end
    #end
    #local Prev_D = Best_D;
    #local Prev_I = Best_I;
  #end
  Prev_I
#end

#macro Scan_Within(A, Q, R)
  #local C = 0;
  #for (J, 0, dimension_size(A, 1) - 1)
    #if (vdot(A[J] - Q, A[J] - Q) <= R * R) #local C = C + 1; #end
  #end
  C
#end

#declare S = seed(11);
#macro Random_Array(N)
  #local A = array[N];
  #for (I, 0, N - 1) #local A[I] = <rand(S), rand(S), rand(S)> * 10; #end
  A
#end

// Q queries (half at points of the array), Ks and Rs each.
#macro Compare(N, Queries, Ks, Rs)
  #local A = Random_Array(N);
  #local Ok = true;
  #for (T, 0, Queries - 1)
    #if (mod(T, 2) = 0) #local Q = A[mod(T * 7919, N)]; #else #local Q = <rand(S), rand(S), rand(S)> * 12 - 1; #end
    #for (KI, 0, dimension_size(Ks, 1) - 1)
      #local K = min(Ks[KI], N);
      #if (nearest(A, Q, K) != Scan_Nearest(A, Q, K))
        #local Ok = false;
        #debug concat("  size ", str(N, 0, 0), " query ", str(T, 0, 0), " K ", str(K, 0, 0), ": ",
                      str(nearest(A, Q, K), 0, 0), " against ", str(Scan_Nearest(A, Q, K), 0, 0), "\n")
      #end
    #end
    #for (RI, 0, dimension_size(Rs, 1) - 1)
      #if (count_within(A, Q, Rs[RI]) != Scan_Within(A, Q, Rs[RI])) #local Ok = false; #end
    #end
  #end
  Check(concat("size ", str(N, 0, 0)), Ok)
#end

Compare(1, 6, array[2] {1, 1}, array[3] {0, 1, 100})
Compare(2, 10, array[2] {1, 2}, array[3] {0, 1, 100})
Compare(7, 20, array[7] {1, 2, 3, 4, 5, 6, 7}, array[3] {0, 2, 100})
Compare(100, 20, array[5] {1, 2, 3, 50, 100}, array[3] {0, 1, 3})
Compare(1000, 10, array[3] {1, 2, 10}, array[3] {0, 0.5, 2})
Compare(100000, 2, array[2] {1, 2}, array[2] {0, 0.3})

// nearest(P, P[I]) is I for distinct points; the table of own points the
// index builds after many such queries answers as the scan does.
#declare A = Random_Array(400);
#declare Ok = true;
#for (I, 0, 399)
  #if (nearest(A, A[I]) != I) #declare Ok = false; #end
  #if (mod(I, 20) = 0 & nearest(A, A[I], 2) != Scan_Nearest(A, A[I], 2)) #declare Ok = false; #end
#end
#for (I, 0, 399, 37)
  #if (nearest(A, A[I], 3) != Scan_Nearest(A, A[I], 3)) #declare Ok = false; #end
#end
Check("own points", (Ok))

// Ties: a 3x3x3 lattice written twice; from the centre six points tie at
// distance 1, twelve at sqrt 2, eight at sqrt 3, each twice.
#declare L = array[54];
#for (I, 0, 26)
  #declare L[I] = <mod(I, 3), mod(div(I, 3), 3), div(I, 9)>;
  #declare L[53 - I] = L[I];
#end
#declare Ok = true;
#for (K, 1, 54)
  #if (nearest(L, <1, 1, 1>, K) != Scan_Nearest(L, <1, 1, 1>, K)) #declare Ok = false; #end
  #if (nearest(L, <0.5, 1, 1>, K) != Scan_Nearest(L, <0.5, 1, 1>, K)) #declare Ok = false; #end
#end
Check("lattice ties", (Ok & nearest(L, <1, 1, 1>) = 13 & nearest(L, <1, 1, 1>, 2) = 40
                       & count_within(L, <1, 1, 1>, 1) = 14 & count_within(L, <1, 1, 1>, sqrt(2)) = 38))

Check("r zero", (count_within(L, <1, 1, 1>, 0) = 2 & count_within(L, <1, 1, 1.5>, 0) = 0
                 & count_within(L, <2, 2, 2>, 0) = 2))

// The index is built once and dropped when an element of its array is written.
#declare W = array[3] {<0, 0, 0>, <1, 0, 0>, <5, 0, 0>}
#declare Before = nearest(W, <4, 0, 0>);
#declare W[2] = <-5, 0, 0>;
#declare After = nearest(W, <4, 0, 0>);
#declare W[0] = <4, 0, 0.1>;
#declare Again = nearest(W, <4, 0, 0>);
Check("element written", (Before = 2 & After = 1 & Again = 0 & count_within(W, <4, 0, 0>, 1) = 1))

// A new array of the same name (the old one destroyed) gets its own index.
#declare W = array[2] {<10, 0, 0>, <4, 0, 0>}
#declare First = nearest(W, <4, 0, 0>);
#declare W = array[2] {<4, 0, 0>, <10, 0, 0>}
Check("redeclared array", (First = 1 & nearest(W, <4, 0, 0>) = 0))
