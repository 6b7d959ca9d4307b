// Shared by the scene tests in this directory: count checks, print a FAIL
// line for each one that does not hold, and one RESULT line at the end that
// the test's expect-debug regex requires verbatim (so a check that stops
// running changes the count and fails the test too).
#ifndef (Checks_Inc_Temp)
#declare Checks_Inc_Temp = 1;

#declare Check_Count = 0;
#declare Check_Failures = 0;

#macro Check(Name, Ok)
  #declare Check_Count = Check_Count + 1;
  #if (!(Ok))
    #declare Check_Failures = Check_Failures + 1;
    #debug concat("FAIL ", Name, "\n")
  #end
#end

// Which branches ran, as digits in order: 0 none, 1 branch 1, 12 branches 1 then 2.
#macro Check_Ran(Name, Got, Want)
  #if (Got != Want)
    Check(concat(Name, ": ran ", str(Got, 0, 0), ", want ", str(Want, 0, 0)), false)
  #else
    Check(Name, true)
  #end
#end

// X in scientific notation, e.g. "3.125e-13" (str() has no exponent form).
#macro Sci(X)
  #if (abs(X) < 1e-300)
    "0"
  #else
    #local Sci_E = floor(log(abs(X)));
    concat(str(X / pow(10, Sci_E), 0, 3), "e", str(Sci_E, 0, 0))
  #end
#end

#macro Check_Report(Suite)
  #debug concat("RESULT ", Suite, " checks=", str(Check_Count, 0, 0), " failed=", str(Check_Failures, 0, 0), "\n")
#end

#end
