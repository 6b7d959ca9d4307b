// token_cache_error_line.pov with CR LF line ends (a newline read as two
// bytes, pushed back as one): the line of an error in a replayed body.
// expect-error: Parse Error: Expected 'numeric expression', undeclared identifier 'Not_Declared' found instead
// expect-error-file: token_cache_error_crlf\.pov$
// expect-error-line: 16
// expect-debug: ^pass 3 fine$
// expect-no-debug: ^pass 4
#version 3.7;
#macro Term(N)
  #if (N < 4)
    #local R = N * 2;
  #else
    // the same tokens as above, then
    #local R = N
      *
        Not_Declared;
  #end
  R
#end
#for (I, 0, 9)
  #declare V = 1 + Term(I);
  #debug concat("pass ", str(I, 0, 0), " fine\n")
#end
