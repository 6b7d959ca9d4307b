#include "massscene/placement/sampling.h"

#include <algorithm>
#include <cmath>

#include "massscene/boundary.h"

namespace massscene {

Vec3 uniform_in_box(const Box& box, double u1, double u2, double u3) {
    const Vec3 d = box.diagonal();
    return {box.min.x + u1 * d.x, box.min.y + u2 * d.y, box.min.z + u3 * d.z};
}

Vec3 uniform_on_unit_sphere(double u1, double u2) {
    const double z = 1 - 2 * u1;
    const double r = std::sqrt(std::max(0.0, 1 - z * z));
    const double phi = 2 * kPi * u2;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

Vec3 uniform_on_unit_disc(double u1, double u2) {
    const double r = std::sqrt(u1);
    const double phi = 2 * kPi * u2;
    return {r * std::cos(phi), r * std::sin(phi), 0};
}

void orthonormal_basis(const Vec3& n, Vec3& a, Vec3& b) {
    const double sign = std::copysign(1.0, n.z);
    const double p = -1 / (sign + n.z);
    const double q = n.x * n.y * p;
    a = {1 + sign * n.x * n.x * p, sign * q, -sign * n.x};
    b = {q, sign + n.y * n.y * p, -n.y};
}

Sphere3 bounding_sphere(const Box& box) {
    const double half_diagonal = 0.5 * length(box.diagonal());
    return {box.centre(), half_diagonal * (1 + 1e-3) + 4 * boundary_epsilon(box)};
}

}  // namespace massscene
