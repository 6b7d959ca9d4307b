// A layout whose candidates all fail still reports progress by time: no
// point is ever accepted (inside an open mesh nothing is inside), yet a
// progress line comes every 2 s, then the early-stop warning.
// expect-debug: ^#layout at line 8: 0 of 5 points so far \([0-9]+ tries, 2\.[0-9] s\)$
// expect-warning: gave up after 150000000 unsuccessful tries in a row; found 0 of 5 points
#version 3.7;
#macro M(P) #end
#layout { inside mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } triangle { <0,0,0>, <0,0,1>, <0,1,0> } }
  count 5 tries 150000000 macro M }
