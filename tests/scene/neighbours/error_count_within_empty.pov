// count_within() on an empty array is an error (contract section 5).
// expect-error: count_within: the array of points is empty
// expect-error-line: 7
#version 3.7;
#macro Nothing() #end
#layout { inside sphere { 0, 1 } count 0 into E macro Nothing }
#declare C = count_within(E, <0, 0, 0>, 1);
