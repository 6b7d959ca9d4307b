// A layout macro may declare 0 to 5 parameters and gets the first k of
// Point, Normal, Colour, Index, Accept, whatever their names.
// expect-exit: 0
// expect-debug: arity 0 calls=4 PASS$
// expect-debug: arity 1 point PASS$
// expect-debug: arity 2 normal PASS$
// expect-debug: arity 3 colour PASS$
// expect-debug: arity 4 index PASS$
// expect-debug: arity 5 accept PASS$
#version 3.7;
#include "layout_check.inc"

#declare Obj = sphere { <1, 2, 3>, 0.5 pigment { rgbft <0.1, 0.2, 0.3, 0.4, 0.5> } }
#declare N = 4;

#declare Calls = 0;
#macro M0() #declare Calls = Calls + 1; #end
#layout { on_surface Obj count N seed 1 macro M0 }
Check(concat("arity 0 calls=", str(Calls, 0, 0)), (Calls = N))

#declare Ok = true;
#macro M1(Where)
  #if (abs(vlength(Where - <1, 2, 3>) - 0.5) > 1e-6) #declare Ok = false; #end
#end
#layout { on_surface Obj count N seed 1 macro M1 }
Check("arity 1 point", (Ok))

#declare Ok = true;
#macro M2(Where, Up)
  #if (vlength(Up - (Where - <1, 2, 3>)/0.5) > 1e-6) #declare Ok = false; #end
#end
#layout { on_surface Obj count N seed 1 macro M2 }
Check("arity 2 normal", (Ok))

#declare Ok = true;
#macro M3(Where, Up, Paint)
  #local D = vlength(<Paint.red - 0.1, Paint.green - 0.2, Paint.blue - 0.3>)
           + vlength(<Paint.filter - 0.4, Paint.transmit - 0.5, 0>);
  #if (D > 1e-6) #declare Ok = false; #end
#end
#layout { on_surface Obj count N seed 1 macro M3 }
Check("arity 3 colour", (Ok))

#declare Ok = true;
#declare Next = 0;
#macro M4(Where, Up, Paint, K)
  #if (K != Next) #declare Ok = false; #end
  #declare Next = Next + 1;
#end
#layout { on_surface Obj count N seed 1 macro M4 }
Check("arity 4 index", ((Ok) & (Next = N)))

#declare Ok = true;
#declare Calls = 0;
#macro M5(Where, Up, Paint, K, Keep)
  #if (Keep != true) #declare Ok = false; #end
  #declare Calls = Calls + 1;
  #declare Keep = (mod(Calls, 2) = 0);
#end
#layout { on_surface Obj count N seed 1 into Kept macro M5 }
Check("arity 5 accept", ((Ok) & (Calls = 2*N) & (dimension_size(Kept, 1) = N)))
