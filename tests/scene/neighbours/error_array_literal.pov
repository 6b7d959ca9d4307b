// An array literal is refused with a hint to declare it first.
// expect-error: nearest: the first parameter needs an array identifier, not an array literal
// expect-error-line: 5
#version 3.7;
#declare I = nearest(array[2] {<0, 0, 0>, <1, 0, 0>}, <0, 0, 0>);
