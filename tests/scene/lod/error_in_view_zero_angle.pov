// Mass_In_View with a non-positive ANGLE is an error.
// expect-error: Mass_In_View: ANGLE must be positive \(it is 0(\.0*)?\)
// expect-error-file: massscene\.inc
#version 3.7;
#include "massscene.inc"
#declare V = Mass_In_View(<0, 0, 1>, <0, 0, 0>, z, 0, 5);
