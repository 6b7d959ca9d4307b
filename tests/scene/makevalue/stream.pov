// makevalue() takes exactly one step of its stream per call: interleaved
// with rand() on the same stream, every rand() returns what a twin stream
// returns at the same step, and every makevalue() is F^-1 of the twin's
// value at its step. DISPERSION = 0 returns CENTRE exactly and still takes
// its step. Other streams are untouched.
// expect-exit: 0
// expect-debug: ^RESULT makevalue-stream checks=8 failed=0$
#version 3.7;
global_settings { assumed_gamma 1 }
#include "checks.inc"

#declare Ramp = array[2] {0, 1}
#declare Gauss = array[9] {0.0, 0.1, 0.5, 0.9, 1.0, 0.9, 0.5, 0.1, 0.0}

// Pattern per round: makevalue, rand, rand, makevalue, makevalue, rand.
#declare S = seed(2024);
#declare T = seed(2024);
#declare Other = seed(2024);
#declare Rand_Mismatches = 0;
#declare Value_Worst = 0;
#for (I, 1, 500)
  #declare V1 = makevalue(Ramp, 0, 1, S);
  #declare R1 = rand(S);
  #declare R2 = rand(S);
  #declare V2 = makevalue(Ramp, 0, 1, S);
  #declare V3 = makevalue(Ramp, 0, 1, S);
  #declare R3 = rand(S);
  #declare U1 = rand(T); #declare U2 = rand(T); #declare U3 = rand(T);
  #declare U4 = rand(T); #declare U5 = rand(T); #declare U6 = rand(T);
  #if (R1 != U2 | R2 != U3 | R3 != U6) #declare Rand_Mismatches = Rand_Mismatches + 1; #end
  #declare Value_Worst = max(Value_Worst, abs(V1 - (2 * sqrt(U1) - 1)), abs(V2 - (2 * sqrt(U4) - 1)), abs(V3 - (2 * sqrt(U5) - 1)));
#end
Check(concat("interleaved rand() agrees with the twin: ", str(Rand_Mismatches, 0, 0), " mismatching rounds"), (Rand_Mismatches = 0))
Check(concat("interleaved makevalue() is F^-1 of the twin's step: worst ", Sci(Value_Worst)), (Value_Worst <= 1e-12))
Check("a third stream with the same seed was not advanced", (rand(Other) = rand(seed(2024))))

// DISPERSION = 0: CENTRE exactly, one step taken.
#declare S = seed(8);
#declare T = seed(8);
#declare Exact = 1;
#for (I, 1, 100)
  #declare V = makevalue(Gauss, 170.125, 0, S);
  #if (V < 170.125 | V > 170.125) #declare Exact = 0; #end
  #declare Dummy = rand(T);
#end
Check("DISPERSION = 0 returns CENTRE exactly", Exact)
Check("DISPERSION = 0 still advances the stream once per call", (rand(S) = rand(T)))
#declare Other_Ramp = array[2] {0, 1}
#declare V = makevalue(Other_Ramp, -3.5, 0, S);
Check("DISPERSION = 0 with any density", (V >= -3.5 & V <= -3.5))

// STREAM given as any float expression naming a stream, e.g. from an array.
#declare Streams = array[2] {seed(1), seed(2)}
#declare Twin = seed(2);
#declare V = makevalue(Ramp, 0, 1, Streams[1]);
#declare U = rand(Twin);
Check("STREAM from an array element", (abs(V - (2 * sqrt(U) - 1)) <= 1e-12))
#declare V = makevalue(Ramp, 0, 1, Streams[0] + 1);
#declare U = rand(Twin);
Check("STREAM as an expression", (abs(V - (2 * sqrt(U) - 1)) <= 1e-12))

Check_Report("makevalue-stream")
