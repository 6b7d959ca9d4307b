// The state of the extensions belongs to one parse, not to the process: in
// an animation every frame warns of its own #alternative whose
// probabilities sum above 1 (the sum differs per frame, so each warning is
// told apart), and makevalue's density cache starts afresh per frame.
// povray-options: +KFI1 +KFF3 +KI0 +KF1
// expect-warning: warning_each_frame\.pov' line 13: Parse Warning: #alternative at line 13: the #case probabilities sum to 1\.1, more than 1
// expect-warning: alternative at line 13: the #case probabilities sum to 1\.2, more than 1
// expect-warning: alternative at line 13: the #case probabilities sum to 1\.3, more than 1
// expect-debug: ^frame 1 value 0\.5$
// expect-debug: ^frame 3 value 0\.5$
#version 3.7;
#declare S = seed(1);
#alternative (0.5) #case (0.5) #case (0.5 + frame_number / 10) #end
#declare D = array[2] {1, 1};
#declare D[0] = 1; // a written element drops the cached table, in every frame
#declare V = makevalue(D, 0.5, 0, S);
#debug concat("frame ", str(frame_number, 0, 0), " value ", str(V, 0, 1), "\n")
