// Warping uniforms into the shapes the samplers draw from.
#ifndef MASSSCENE_PLACEMENT_SAMPLING_H
#define MASSSCENE_PLACEMENT_SAMPLING_H

#include "massscene/vec3.h"

namespace massscene {

constexpr double kPi = 3.14159265358979323846;

// Uniform in the box from three uniforms.
Vec3 uniform_in_box(const Box& box, double u1, double u2, double u3);

// Uniform on the unit sphere from two uniforms (z = 1 - 2 u1, Archimedes).
Vec3 uniform_on_unit_sphere(double u1, double u2);

// Uniform on the unit disc from two uniforms, as (x, y) in a Vec3 with z = 0.
Vec3 uniform_on_unit_disc(double u1, double u2);

// Unit vectors a, b with (a, b, n) orthonormal; n must be unit (Duff et al. 2017).
void orthonormal_basis(const Vec3& n, Vec3& a, Vec3& b);

struct Sphere3 {
    Vec3 centre;
    double radius;
};

// The sphere around the box's centre through its corners, enlarged slightly so
// rays started on it begin strictly outside the object.
Sphere3 bounding_sphere(const Box& box);

}  // namespace massscene

#endif  // MASSSCENE_PLACEMENT_SAMPLING_H
