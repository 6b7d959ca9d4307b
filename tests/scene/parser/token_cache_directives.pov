// Loop bodies replayed from the token cache (patch 0017) with directives
// inside: #if/#elseif/#else, #switch/#case/#range, #break out of #while and
// #for, #include, nested loops, comments, string literals with escapes and
// numbers in every form, #version changed and back. Each pass must do what a first reading does.
// expect-debug: ^pass 0 zero "q" 0\.5 1000 2\.5$
// expect-debug: ^pass 1 one "q" 0\.5 1000 2\.5$
// expect-debug: ^pass 2 many "q" 0\.5 1000 2\.5$
// expect-debug: ^pass 3 many "q" 0\.5 1000 2\.5$
// expect-debug: ^switch a b c c d$
// expect-debug: ^break at 4, included 4$
// expect-debug: ^nested 1:1 1:2 2:1 2:2 2:3 3:1 3:2 3:3 3:4$
// expect-debug: ^for break 0 1 2$
// expect-debug: ^tests 1 0 1 1 0$
// expect-debug: ^versions 3\.7 3\.5 3\.7$
#version 3.7;
global_settings { assumed_gamma 1 }
#declare I = 0;
#while (I < 4)
  /* a block comment /* nested */ still in it */
  #if (I = 0)
    #declare Word = "zero";
  #elseif (I = 1) // a line comment
    #declare Word = "one";
  #else
    #declare Word = "many";
  #end
  #debug concat("pass ", str(I, 0, 0), " ", Word, " \"q\" ", str(.5, 0, 1), " ", str(1e3, 0, 0), " ", str(2.5E-7*1e7, 0, 1), "\n")
  #declare I = I + 1;
#end

#declare Text = "switch";
#for (K, 0, 4)
  #switch (K)
    #case (0) #declare Text = concat(Text, " a"); #break
    #case (1) #declare Text = concat(Text, " b"); #break
    #range (2, 3) #declare Text = concat(Text, " c"); #break
    #else #declare Text = concat(Text, " d");
  #end
#end
#debug concat(Text, "\n")

#declare Included = 0;
#declare I = 0;
#while (true)
  #if (I >= 4)
    #break
  #end
  #include "token_cache_inc.inc"
  #declare I = I + 1;
#end
#debug concat("break at ", str(I, 0, 0), ", included ", str(Included, 0, 0), "\n")

#declare Text = "nested";
#for (A, 1, 3)
  #declare B = 1;
  #while (B <= A + 1)
    #declare Text = concat(Text, " ", str(A, 0, 0), ":", str(B, 0, 0));
    #declare B = B + 1;
  #end
#end
#debug concat(Text, "\n")

#declare Text = "for break";
#for (K, 0, 10)
  #if (K = 3) #break #end
  #declare Text = concat(Text, " ", str(K, 0, 0));
#end
#debug concat(Text, "\n")

#declare Text = "tests";
#for (K, 1, 5)
  #declare Text = concat(Text, " ", str((K != 2) * (K <= 4) * (K >= 1) * (K < 5 ? K != 5 : 0), 0, 0));
#end
#debug concat(Text, "\n")

#declare Text = "versions";
#for (K, 0, 2)
  #if (K = 1) #version 3.5; #else #version 3.7; #end
  #declare Text = concat(Text, " ", str(version, 0, 1));
#end
#debug concat(Text, "\n")
sphere { 0, 1 pigment { rgb 1 } }
