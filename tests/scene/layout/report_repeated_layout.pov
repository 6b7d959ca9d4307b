// A #layout run 30 times (in a macro, in a loop) reports its first run as it
// ends and, at the end of the parse, one line adding up the 30 runs; the runs
// in between say nothing (-V, the tests' default). Run k wants 10 + k points,
// so each run's line is told apart: 10 + ... + 39 = 735. A layout run once
// has no summary line.
// expect-debug: ^#layout at line 14: inside placed 10 of 10 points in \d+ tries
// expect-debug: ^after the loop$
// expect-debug: ^#layout at line 18: on_surface uniform placed 5 of 5 points
// expect-debug: ^#layout at line 14: inside ran 30 times, placed 735 of 735 points in \d+ tries, [0-9.]+ s in all$
// expect-no-debug: placed (1[1-9]|[23][0-9]) of
// expect-no-debug: line 18: .* ran
#version 3.7;
#macro Nothing(P) #end
#macro Patch(C, N) #layout { inside sphere { C, 1 } count N seed 2 macro Nothing } #end
#for (I, 0, 29) Patch(<I, 0, 0>, 10 + I) #end
#debug "after the loop\n"
sphere { 0, 1 pigment { rgb 1 } }
#layout { on_surface sphere { 0, 1 } count 5 macro Nothing }
