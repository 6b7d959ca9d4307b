// Included by error_case_in_include.pov: the #case clauses of an
// #alternative whose #end lies in the including file.
#case (0.5) #declare A = 1;
#case (0.5) #declare A = 2;
