// With +V every run of a repeated #layout reports its own line as it ends;
// the summary at the end of the parse still adds the 30 runs up (run k wants
// 10 + k points: 10 + ... + 39 = 735).
// povray-options: +V
// expect-debug: ^#layout at line 12: inside placed 10 of 10 points
// expect-debug: ^#layout at line 12: inside placed 25 of 25 points
// expect-debug: ^#layout at line 12: inside placed 39 of 39 points
// expect-debug: ^after the loop$
// expect-debug: ^#layout at line 12: inside ran 30 times, placed 735 of 735 points in \d+ tries, [0-9.]+ s in all$
#version 3.7;
#macro Nothing(P) #end
#macro Patch(C, N) #layout { inside sphere { C, 1 } count N seed 2 macro Nothing } #end
#for (I, 0, 29) Patch(<I, 0, 0>, 10 + I) #end
#debug "after the loop\n"
sphere { 0, 1 pigment { rgb 1 } }
