#include "massscene/placement/surface_probe_sampler.h"

#include "massscene/boundary.h"
#include "massscene/placement/sampling.h"

namespace massscene {

double default_probe_radius(const Box& bounds) { return length(bounds.diagonal()) / 50; }

bool sample_surface_probe(const Geometry& geometry, const Box& bounds, UniformSource& uniforms, double radius,
                          Candidate& out) {
    const double u1 = uniforms.next(), u2 = uniforms.next(), u3 = uniforms.next();
    const double u4 = uniforms.next(), u5 = uniforms.next();
    const double r = radius > 0 ? radius : default_probe_radius(bounds);
    if (!(r > 0)) return false;  // a point-sized object has no surface to find
    const Vec3 reach(r, r, r);
    const Vec3 centre = uniform_in_box({bounds.min - reach, bounds.max + reach}, u1, u2, u3);
    const Vec3 toward_centre = -uniform_on_unit_sphere(u4, u5);
    const Vec3 start = centre - toward_centre * r;
    const double eps = boundary_epsilon(bounds);
    Hit hit;
    if (!first_boundary_hit(geometry, start, toward_centre, r, eps, hit)) return false;
    out = surface_candidate(geometry, hit, toward_centre, eps);
    return true;
}

}  // namespace massscene
