// #alternative wherever #switch is valid: inside object blocks (union, CSG
// members, object modifiers), texture and pigment blocks, macros (called at
// top level and inside blocks), #while and #for loops. Each check reads
// back what the chosen branch emitted (inside(), pigment colour, counts).
// expect-exit: 0
// expect-debug: ^RESULT alternative-contexts checks=17 failed=0$
#version 3.7;
global_settings { assumed_gamma 1 }
#include "checks.inc"

// Inside an object block: the branch emits a member of the union.
#macro Shape(V)
  union {
    sphere { <0, 0, 0>, 0.1 }
    #alternative (V)
      #case (0.5) sphere { <5, 0, 0>, 0.5 }
      #case (0.5) box { <-0.5, 4.5, -0.5>, <0.5, 5.5, 0.5> }
      #else cylinder { <0, 0, 4.5>, <0, 0, 5.5>, 0.5 }
    #end
  }
#end
#declare A = Shape(0.25);
#declare B = Shape(1);
#declare C = Shape(-1);
Check("union member from branch 1", (inside(A, <5, 0, 0>) & !inside(A, <0, 5, 0>) & !inside(A, <0, 0, 5>)))
Check("union member from branch 2 at V = 1", (!inside(B, <5, 0, 0>) & inside(B, <0, 5, 0>) & !inside(B, <0, 0, 5>)))
Check("union member from #else", (!inside(C, <5, 0, 0>) & !inside(C, <0, 5, 0>) & inside(C, <0, 0, 5>)))

// Inside an object's modifiers: a transformation chosen by probability.
#macro Moved(V)
  sphere { 0, 0.5
    #alternative (V)
      #case (0.3) translate x * 3
      #case (0.7) translate y * 3
    #end
  }
#end
#declare M1 = Moved(0.1);
#declare M2 = Moved(0.3);
Check("modifier from branch 1", (inside(M1, <3, 0, 0>) & !inside(M1, <0, 3, 0>)))
Check("modifier from branch 2", (inside(M2, <0, 3, 0>) & !inside(M2, <3, 0, 0>)))

// Inside CSG: the chosen branch is a difference's subtrahend.
#declare D = difference {
  box { -1, 1 }
  #alternative (0.9)
    #case (0.5) sphere { <1, 0, 0>, 0.5 }
    #case (0.5) sphere { <-1, 0, 0>, 0.5 }
  #end
}
Check("CSG member from branch 2", (inside(D, <0.9, 0, 0>) & !inside(D, <-0.9, 0, 0>)))

// Inside texture and pigment blocks.
#macro Paint(V)
  #alternative (V)
    #case (0.6) color rgb <1, 0, 0>
    #case (0.4) color rgb <0, 0, 1>
    #else color rgb <0, 1, 0>
  #end
#end
#declare F1 = function { pigment { Paint(0.59) } }
#declare F2 = function { pigment { Paint(0.6) } }
#declare F3 = function { pigment { Paint(1.01) } }
Check("pigment from branch 1", (F1(0, 0, 0).red = 1 & F1(0, 0, 0).blue = 0))
Check("pigment from branch 2", (F2(0, 0, 0).blue = 1 & F2(0, 0, 0).red = 0))
Check("pigment from #else", (F3(0, 0, 0).green = 1))

#declare T = texture {
  #alternative (0.7)
    #case (0.5) pigment { color rgb 0.25 }
    #case (0.5) pigment { color rgb 0.75 }
  #end
  finish { ambient 1 }
}
#declare G = function { pigment {
  #alternative (0.7)
    #case (0.5) color rgb 0.25
    #case (0.5) color rgb 0.75
  #end
} }
Check("pigment inside a function block", (G(0, 0, 0).red = 0.75))
#declare Ran = 0;
#declare TX = texture {
  pigment { color rgb 0.5 }
  #alternative (0.6)
    #case (0.5) finish { phong 1 } #declare Ran = Ran * 10 + 1;
    #case (0.5) normal { bumps 0.5 } finish { phong 0 } #declare Ran = Ran * 10 + 2;
  #end
}
Check_Ran("texture block: modifiers from branch 2", Ran, 2)
#declare O = sphere { 0, 1 texture { TX } }

// Inside macros, as the paper uses it, called from a loop: exactly one
// branch per call.
#declare Counts = array[3] {0, 0, 0}
#macro Choose(V)
  #alternative (V)
    #case (0.25) #declare Counts[0] = Counts[0] + 1;
    #case (0.25) #declare Counts[1] = Counts[1] + 1;
    #case (0.5)  #declare Counts[2] = Counts[2] + 1;
  #end
#end
#for (I, 0, 99)
  Choose(I / 100)
#end
Check_Ran("in a macro in a #for: branch 1 count", Counts[0], 25)
Check_Ran("branch 2 count", Counts[1], 25)
Check_Ran("branch 3 count", Counts[2], 50)

// Directly in a #while loop, every iteration picks exactly one branch.
#declare S = seed(77);
#declare N = 0;
#declare Picked = 0;
#while (N < 1000)
  #alternative (rand(S))
    #case (0.1) #declare Picked = Picked + 1;
    #case (0.2) #declare Picked = Picked + 1;
    #case (0.3) #declare Picked = Picked + 1;
    #case (0.4) #declare Picked = Picked + 1;
  #end
  #declare N = N + 1;
#end
Check_Ran("in a #while: one branch per iteration", Picked, 1000)

// A macro emitting objects by #alternative, invoked inside a union.
#macro Item(V)
  #alternative (V)
    #case (0.5) sphere { <0, 0, 0>, 1 }
    #case (0.5) sphere { <0, 0, 10>, 1 }
  #end
#end
#declare U = union { Item(0.1) Item(0.9) sphere { <0, 0, 20>, 1 } }
Check("macro in a union, both calls emitted", (inside(U, <0, 0, 0>) & inside(U, <0, 0, 10>) & inside(U, <0, 0, 20>)))

// A loop inside a branch emits several objects into a union.
#declare L = union {
  #alternative (0.5)
    #case (1)
      #for (I, 0, 2) sphere { <I * 3, 0, 0>, 1 } #end
  #end
  sphere { <0, -10, 0>, 1 }
}
Check("loop in a branch inside a union", (inside(L, <0, 0, 0>) & inside(L, <3, 0, 0>) & inside(L, <6, 0, 0>) & !inside(L, <9, 0, 0>)))

// Inside a #declare'd object used at top level: the scene has one object.
object { Shape(0.75) }

Check_Report("alternative-contexts")
