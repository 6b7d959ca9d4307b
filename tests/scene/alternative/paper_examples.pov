// The paper's #alternative examples (section 3.2), as written: trousers
// chosen 60/40 and the letter soup 86/8/6, in a macro, with VALUE drawn by
// rand() for each object. Counts over 10 000 objects within 4.5 sigma.
// expect-exit: 0
// expect-debug: ^RESULT alternative-paper checks=7 failed=0$
#version 3.7;
global_settings { assumed_gamma 1 }
#include "checks.inc"

#declare Long = 0;
#declare Short = 0;
#declare Letters = 0;
#declare Carrots = 0;
#declare Parsley = 0;
#macro longTrousersMacro()  #declare Long = Long + 1;   cylinder { 0, y, 0.1 } #end
#macro shortTrousersMacro() #declare Short = Short + 1; cylinder { 0, 0.5 * y, 0.1 } #end
#macro letter()  #declare Letters = Letters + 1; box { 0, 1 } #end
#macro carrot()  #declare Carrots = Carrots + 1; sphere { 0, 1 } #end
#macro parsley() #declare Parsley = Parsley + 1; disc { 0, y, 1 } #end

#declare random_stream = seed(1234);

// As written in the paper.
#macro soupElement()
    #alternative (random_value)
        #case (0.86) letter()
        #case (0.08) carrot()
        #case (0.06) parsley()
    #end
#end

#declare N = 10000;
#declare Soup = union {
  #for (I, 1, N)
    #declare random_value = rand(random_stream);
    object { soupElement() translate x * I }
  #end
}
#declare People = union {
  #for (I, 1, N)
    #declare random_value = rand(random_stream);
    // As written in the paper.
    #alternative (random_value)
        #case (0.60) longTrousersMacro()
        #case (0.40) shortTrousersMacro()
    #end
  #end
}

#macro Within(Name, Count, P)
  #local Sigma = sqrt(N * P * (1 - P));
  #local Z = (Count - N * P) / Sigma;
  Check(concat(Name, ": ", str(Count, 0, 0), " of ", str(N, 0, 0), ", z = ", str(Z, 0, 2), ", limit 4.5"), (abs(Z) <= 4.5))
#end
Check_Ran("every object chose exactly one soup element", Letters + Carrots + Parsley, N)
Check_Ran("every person got exactly one pair of trousers", Long + Short, N)
Within("letter", Letters, 0.86)
Within("carrot", Carrots, 0.08)
Within("parsley", Parsley, 0.06)
Within("long trousers", Long, 0.60)
Within("short trousers", Short, 0.40)
#debug concat("soup: ", str(Letters, 0, 0), " letters, ", str(Carrots, 0, 0), " carrots, ", str(Parsley, 0, 0), " parsley; trousers: ", str(Long, 0, 0), " long, ", str(Short, 0, 0), " short\n")
Check_Report("alternative-paper")
