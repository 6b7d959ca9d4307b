// Mass_Detail with FAR < NEAR is an error that names the macro and both values.
// expect-error: Mass_Detail: needs 0 <= NEAR <= FAR \(NEAR is 10(\.0*)?, FAR 5(\.0*)?\)
// expect-error-file: massscene\.inc
#version 3.7;
#include "massscene.inc"
#declare D = Mass_Detail(<0, 0, 1>, <0, 0, 0>, 10, 5);
