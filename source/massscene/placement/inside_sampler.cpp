#include "massscene/placement/inside_sampler.h"

#include "massscene/placement/sampling.h"

namespace massscene {

bool sample_inside(const Geometry& geometry, const Box& bounds, UniformSource& uniforms, Candidate& out) {
    const double u1 = uniforms.next(), u2 = uniforms.next(), u3 = uniforms.next();
    const Vec3 p = uniform_in_box(bounds, u1, u2, u3);
    if (!geometry.inside(p)) return false;
    out = {p, Vec3(0, 1, 0), nullptr, Vec3(0, 0, 0)};
    return true;
}

}  // namespace massscene

namespace massscene {

bool sample_inside_cover(const Geometry& geometry, const BoxCover& cover, UniformSource& uniforms, Candidate& out) {
    const double u_box = uniforms.next(), u1 = uniforms.next(), u2 = uniforms.next(), u3 = uniforms.next();
    const double u_keep = uniforms.next();
    Vec3 p;
    if (!cover.draw(u_box, u1, u2, u3, u_keep, p) || !geometry.inside(p)) return false;
    out = {p, Vec3(0, 1, 0), nullptr, Vec3(0, 0, 0)};
    return true;
}

}  // namespace massscene
