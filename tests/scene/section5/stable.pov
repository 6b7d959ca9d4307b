// stable (contract section 5): candidate k takes its numbers from a stream of
// its own, and Index is k. A second run whose macro refuses every third
// Index agrees with the first on the position of every Index both accept
// (no min_distance); raising count from 100 to 200 keeps the first 100
// points; without stable, Index counts accepted points.
// expect-debug: stable refusals move no other point PASS$
// expect-debug: stable index is the candidate number PASS$
// expect-debug: stable larger count keeps the first points PASS$
// expect-debug: stable on_top and surface too PASS$
#version 3.7;
global_settings { assumed_gamma 1 }
#macro Check(Name, Ok)
  #debug concat(Name, #if (Ok) " PASS\n" #else " FAIL\n" #end)
#end

#declare Max_K = 20000;
#macro Record(Name, P, Index)
  #if (Index >= Max_K) #error "stable test: raise Max_K" #end
  #declare Name[Index] = P;
#end

#declare All = array[Max_K];
#declare Some = array[Max_K];
#declare Last_Index = -1;
#declare Increasing = true;
#macro Keep_All(P, Nrm, Col, Index, Accept)
  #if (Index <= Last_Index) #declare Increasing = false; #end
  #declare Last_Index = Index;
  Record(All, P, Index)
#end
#macro Refuse_Third(P, Nrm, Col, Index, Accept)
  #if (mod(Index, 3) = 0) #declare Accept = false; #else Record(Some, P, Index) #end
#end
#declare Shape = sphere { 0, 1 }
// A shell, so that candidates fail: its cover is the outer ball, and half
// of the ball (the inner 0.8^3 = 0.512) is not inside.
#declare Shell = difference { sphere { 0, 1 } sphere { 0, 0.8 } }
#layout { inside Shell count 300 seed 9 stable into A_Pts macro Keep_All }
#layout { inside Shell count 300 seed 9 stable macro Refuse_Third }

// Every Index both kept is at one position; count them.
#macro Compare(A, B)
  #local Ok = true;
  #local Common = 0;
  #for (K, 0, Max_K - 1)
    #ifdef (A[K]) #ifdef (B[K])
      #if (vlength(A[K] - B[K]) != 0) #local Ok = false; #end
      #local Common = Common + 1;
    #end #end
  #end
  (Ok & Common > 100)
#end
Check("stable refusals move no other point", (Compare(All, Some)))
// Index grows with the candidates, faster than the count of points (inside
// the shell about half the candidates are kept).
Check("stable index is the candidate number", (Increasing & Last_Index > 400 & dimension_size(A_Pts, 1) = 300))

#declare Few = array[Max_K];
#declare Many = array[Max_K];
#macro Keep_Few(P, Nrm, Col, Index) Record(Few, P, Index) #end
#macro Keep_Many(P, Nrm, Col, Index) Record(Many, P, Index) #end
#layout { on_surface Shape count 100 min_distance 0.05 seed 5 stable macro Keep_Few }
#layout { on_surface Shape count 200 min_distance 0.05 seed 5 stable macro Keep_Many }
#declare Kept = true;
#declare N_Few = 0;
#for (K, 0, Max_K - 1)
  #ifdef (Few[K])
    #declare N_Few = N_Few + 1;
    #ifdef (Many[K]) #if (vlength(Few[K] - Many[K]) != 0) #declare Kept = false; #end #else #declare Kept = false; #end
  #end
#end
Check("stable larger count keeps the first points", (Kept & N_Few = 100))

#declare Top_All = array[Max_K];
#declare Top_Some = array[Max_K];
#macro Top_Keep(P, Nrm, Col, Index, Accept) Record(Top_All, P, Index) #end
#macro Top_Refuse(P, Nrm, Col, Index, Accept)
  #if (mod(Index, 3) = 0) #declare Accept = false; #else Record(Top_Some, P, Index) #end
#end
#layout { on_top Shape count 200 seed 2 stable macro Top_Keep }
#layout { on_top Shape count 200 seed 2 stable macro Top_Refuse }
#declare Surf_All = array[Max_K];
#declare Surf_Some = array[Max_K];
#macro Surf_Keep(P, Nrm, Col, Index, Accept) Record(Surf_All, P, Index) #end
#macro Surf_Refuse(P, Nrm, Col, Index, Accept)
  #if (mod(Index, 3) = 0) #declare Accept = false; #else Record(Surf_Some, P, Index) #end
#end
#layout { on_surface Shape count 200 seed 2 stable macro Surf_Keep }
#layout { on_surface Shape count 200 seed 2 stable macro Surf_Refuse }
Check("stable on_top and surface too", (Compare(Top_All, Top_Some) & Compare(Surf_All, Surf_Some)))
