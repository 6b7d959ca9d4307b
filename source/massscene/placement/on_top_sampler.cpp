#include "massscene/placement/on_top_sampler.h"

#include "massscene/boundary.h"

namespace massscene {

bool sample_on_top(const Geometry& geometry, const Box& bounds, UniformSource& uniforms, Candidate& out) {
    const double u1 = uniforms.next(), u2 = uniforms.next();
    const double eps = boundary_epsilon(bounds);
    // Start clearly above a top that lies exactly on the box, end below its bottom.
    const double margin = 1000 * eps;
    const Vec3 d = bounds.diagonal();
    const Vec3 origin(bounds.min.x + u1 * d.x, bounds.max.y + margin, bounds.min.z + u2 * d.z);
    const Vec3 down(0, -1, 0);
    Hit hit;
    if (!first_boundary_hit(geometry, origin, down, d.y + 2 * margin, eps, hit)) return false;
    out = surface_candidate(geometry, hit, down, eps);
    return true;
}

}  // namespace massscene
