#include "massscene/placement/on_top_sampler.h"

#include "massscene/boundary.h"

namespace massscene {

bool sample_on_top(const Geometry& geometry, const Box& bounds, UniformSource& uniforms, Candidate& out) {
    return sample_on_top(geometry, bounds, uniforms, solid_outside_bounds(geometry, bounds), out);
}

bool sample_on_top(const Geometry& geometry, const Box& bounds, UniformSource& uniforms, bool solid_outside,
                   Candidate& out) {
    const double u1 = uniforms.next(), u2 = uniforms.next();
    const double eps = boundary_epsilon(bounds);
    // Start clearly above a top that lies exactly on the box, end below its bottom.
    const double margin = 1000 * eps;
    const Vec3 d = bounds.diagonal();
    const Vec3 origin(bounds.min.x + u1 * d.x, bounds.max.y + margin, bounds.min.z + u2 * d.z);
    const Vec3 down(0, -1, 0);
    Hit hit;
    Vec3 normal;
    if (!first_boundary_hit_from_outside(geometry, origin, down, d.y + 2 * margin, eps, solid_outside, hit, normal))
        return false;
    out = {hit.point, normal, hit.part, down};
    return true;
}

}  // namespace massscene
