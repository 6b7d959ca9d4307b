// A #while body replayed from the token cache (patch 0017) holds a string
// literal over three lines; on the third pass a token after it is an
// error. Its line must count the string's newlines as reading does.
// expect-error: Parse Error: Expected 'numeric expression', undeclared identifier 'Missing' found instead
// expect-error-file: token_cache_error_after_string\.pov$
// expect-error-line: 18
// expect-debug: ^pass 1 length 13$
// expect-no-debug: ^pass 2
#version 3.7;
#declare I = 0;
#while (I < 5)
  #declare S = "one
two
three"; #declare L = strlen(S);
  #if (I = 2)
    #declare L = L
      +
      Missing;
  #end
  #debug concat("pass ", str(I, 0, 0), " length ", str(L, 0, 0), "\n")
  #declare I = I + 1;
#end
