// The paper's makevalue() examples (section 3.1), as written, and what they
// must give: the height lies in [140, 200] and is F^-1(u) of the gaussian
// example for u = the value rand() would have returned from that stream; the
// constant density returns that u mapped linearly.
// expect-exit: 0
// expect-debug: ^RESULT makevalue-paper checks=5 failed=0$
#version 3.7;
global_settings { assumed_gamma 1 }
#include "checks.inc"
#include "reference_density.inc"

#declare constant_density = array[2] {1.0, 1.0}
#declare gaussian_density = array[9]
    {0.0, 0.1, 0.5, 0.9, 1.0, 0.9, 0.5, 0.1, 0.0}
#declare random_stream = seed(1234);
#declare height = makevalue(gaussian_density, 
    170.0, 30.0, random_stream);

#declare Twin = seed(1234);
#declare U = rand(Twin);
Ref_Prepare(gaussian_density)
#debug concat("height = ", str(height, 0, 6), " cm for u = ", str(U, 0, 9), "\n")
Check(concat("height ", str(height, 0, 6), " in [140, 200]"), (height >= 140 & height <= 200))
Check(concat("F(height) = ", str(Ref_CDF_At(height, 170, 30), 0, 12), " equals u"), (abs(Ref_CDF_At(height, 170, 30) - U) < 1e-12))

#declare Width = makevalue(constant_density, 0.5, 0.5, random_stream);
#declare U = rand(Twin);
Check(concat("constant density on [0, 1] returns u: ", str(Width, 0, 12), " vs ", str(U, 0, 12)), (abs(Width - U) < 1e-15))

// A crowd of 1000 heights: all in range, mean near 170 (the density is
// symmetric with standard deviation 10.78 cm, so 4.5 sigma of the mean of
// 1000 draws is 4.5 * 10.78 / sqrt(1000) = 1.534 cm).
#declare Sum = 0;
#declare Lo = 1000;
#declare Hi = -1000;
#for (I, 1, 1000)
  #declare H = makevalue(gaussian_density, 170.0, 30.0, random_stream);
  #declare Sum = Sum + H;
  #declare Lo = min(Lo, H);
  #declare Hi = max(Hi, H);
#end
Check(concat("1000 heights in [", str(Lo, 0, 2), ", ", str(Hi, 0, 2), "]"), (Lo >= 140 & Hi <= 200))
Check(concat("mean height ", str(Sum / 1000, 0, 3), " within 1.534 cm of 170"), (abs(Sum / 1000 - 170) < 1.534))
Check_Report("makevalue-paper")
