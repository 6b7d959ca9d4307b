// #switch picks the first matching #case or #range, else #else.
// expect-debug: ^0: zero$
// expect-debug: ^1: one or two$
// expect-debug: ^2: one or two$
// expect-debug: ^3: three to five$
// expect-debug: ^6: other$
// expect-no-debug: fell through
#version 3.7;
#for (I, 0, 6)
  #switch (I)
    #case (0)
      #debug concat(str(I, 0, 0), ": zero\n")
    #break
    #case (1)
    #case (2)
      #debug concat(str(I, 0, 0), ": one or two\n")
    #break
    #range (3, 5)
      #if (I = 3) #debug concat(str(I, 0, 0), ": three to five\n") #end
    #break
    #else
      #debug concat(str(I, 0, 0), ": other\n")
  #end
#end
#switch (1)
  #case (1)
  #break
  #case (1)
    #debug "fell through\n"
#end
