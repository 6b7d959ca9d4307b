// What "surface" means for layouts: the boundary of the object's solid, as
// merge has it. A union member's surface lying inside another member is a
// hidden seam, not surface; surfaces without an inside (disc, triangle) are
// kept, and their normal faces the side the ray came from.
#ifndef MASSSCENE_BOUNDARY_H
#define MASSSCENE_BOUNDARY_H

#include "massscene/geometry.h"

namespace massscene {

// Offset for probing both sides of a surface: 1e-6 of the bounds' diagonal,
// but never below what the coordinates' magnitude can resolve.
double boundary_epsilon(const Box& bounds);

// inside(p + eps n) && inside(p - eps n): the hit lies within the solid.
bool is_hidden_seam(const Geometry& geometry, const Hit& hit, double eps);

// Unit normal pointing away from the inside; for a surface without an inside
// on either side, the one facing the ray: dot(n, ray_dir) < 0.
Vec3 outward_normal(const Geometry& geometry, const Hit& hit, const Vec3& ray_dir, double eps);

// The nearest hit with 0 < t <= t_max that is not a hidden seam. all_hits()
// is asked only when the first hit is a seam.
bool first_boundary_hit(const Geometry& geometry, const Vec3& origin, const Vec3& unit_dir, double t_max,
                        double eps, Hit& out);

}  // namespace massscene

#endif  // MASSSCENE_BOUNDARY_H
