// The macro's Accept: refusing the half-space x < 0 leaves no accepted point
// there and the count is still reached; Index counts accepted points only
// (a refused call sees the same Index as the next call); a refused point
// does not block others (min_distance); each refusal is an unsuccessful try.
// expect-exit: 0
// expect-debug: accept none refused in into PASS$
// expect-debug: accept count reached PASS$
// expect-debug: accept index counts accepted PASS$
// expect-debug: accept some refused PASS$
// expect-debug: accept refused points block nothing PASS$
// expect-debug: accept refusal is a try PASS$
// expect-warning: accept.pov. line 55: Parse Warning: #layout at line 55: gave up after 3 unsuccessful tries in a row; found 0 of 5 points
#version 3.7;
#include "layout_check.inc"

#declare Accepted = 0;
#declare Refused = 0;
#declare IndexOk = true;
#macro Half(P, Nrm, Col, Index, Accept)
  #if (Index != Accepted) #declare IndexOk = false; #end
  #if (P.x < 0)
    #declare Accept = false;
    #declare Refused = Refused + 1;
  #else
    #declare Accepted = Accepted + 1;
    sphere { P, 0.01 }
  #end
#end
#layout { on_surface sphere { 0, 1 } count 500 seed 2 into Pts macro Half }
#declare InHalf = 0;
#for (I, 0, dimension_size(Pts, 1) - 1)
  #if (Pts[I].x < 0) #declare InHalf = InHalf + 1; #end
#end
Check("accept none refused in into", (InHalf = 0))
Check("accept count reached", ((dimension_size(Pts, 1) = 500) & (Accepted = 500)))
Check("accept index counts accepted", (IndexOk))
Check("accept some refused", (Refused > 100))

// min_distance 10 in a unit box: one point fits. The first five candidates
// are refused; were they blocking, no sixth candidate would reach the macro.
#declare Calls = 0;
#macro FirstFiveRefused(P, Nrm, Col, Index, Ok)
  #declare Calls = Calls + 1;
  #if (Calls <= 5) #declare Ok = false; #end
#end
#layout { inside box { 0, 1 } count 1 min_distance 10 tries 10 seed 3 into One macro FirstFiveRefused }
Check("accept refused points block nothing", ((Calls = 6) & (dimension_size(One, 1) = 1)))

// Refusing everything: tries 3 means three calls, then the warning.
#declare Calls = 0;
#macro RefuseAll(P, Nrm, Col, Index, Ok)
  #declare Calls = Calls + 1;
  #declare Ok = false;
#end
#layout { inside box { 0, 1 }
  count 5 tries 3 seed 3 into None macro RefuseAll }
Check("accept refusal is a try", ((Calls = 3) & (dimension_size(None, 1) = 0)))
