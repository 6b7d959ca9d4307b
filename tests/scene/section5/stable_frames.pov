// stable across the frames of an animation: the camera moves with clock and
// the macro refuses a different quarter of the Indexes in each frame, yet
// the points of the Indexes every frame keeps (Index divisible by 4) are the
// same: each frame prints the same checksum of them.
// povray-options: +KFI1 +KFF3 +KI0 +KF1
// expect-debug: ^stable frames checksum -?\d+\.\d+ over \d+ indexes$
// expect-debug: ^stable frames first frame written PASS$
// expect-debug: ^stable frames checksum -?\d+\.\d+ over \d+ indexes$
// expect-debug: ^stable frames same as the first PASS$
// expect-debug: ^stable frames checksum -?\d+\.\d+ over \d+ indexes$
// expect-debug: ^stable frames same as the first PASS$
// expect-no-debug: FAIL
#version 3.7;
camera { location <0, 3, -5> + clock * <1, 0, 0> look_at 0 angle 50 }
#declare Sum = 0;
#declare N = 0;
#macro Walker(P, Nrm, Col, Index, Accept)
  #if (mod(Index + frame_number, 4) = 0 & mod(Index, 4) != 0)
    #declare Accept = false;
  #else
    #if (mod(Index, 4) = 0 & Index < 100)
      #declare Sum = Sum + P.x * 1.3 + P.y * 0.7 + P.z + 1;
      #declare N = N + 1;
    #end
    sphere { P, 0.02 }
  #end
#end
#layout { on_top box { -1, 1 } count 100 seed 21 stable macro Walker }
#declare Text = concat("stable frames checksum ", str(Sum, 0, 9), " over ", str(N, 0, 0), " indexes");
#debug concat(Text, "\n")
// The first frame writes its line; later frames compare with it.
#if (frame_number = 1)
  #fopen F "stable_frames.txt" write
  #write (F, "#declare First = \"", Text, "\";\n")
  #fclose F
  #debug "stable frames first frame written PASS\n"
#else
  #include "stable_frames.txt"
  #if (strcmp(First, Text) != 0) #debug "stable frames differ FAIL\n" #else #debug "stable frames same as the first PASS\n" #end
#end
