#include "massscene/placement/surface_uniform_sampler.h"

#include <algorithm>
#include <cmath>

#include "massscene/boundary.h"

namespace massscene {

namespace {
constexpr std::uint64_t kPilotSeed = 0x5eed0fc70f70ULL;
}  // namespace

SurfaceUniformSampler::SurfaceUniformSampler(const Geometry& geometry, const Box& bounds)
    : geometry_(geometry), sphere_(bounding_sphere(bounds)), eps_(boundary_epsilon(bounds)) {
    SplitMix64Uniform pilot(kPilotSeed);
    for (int line = 0; line < kPilotLines; ++line) {
        const double u1 = pilot.next(), u2 = pilot.next(), u3 = pilot.next(), u4 = pilot.next();
        boundary_crossings(u1, u2, u3, u4);
        crossing_bound_ = std::max(crossing_bound_, static_cast<int>(crossings_.size()));
    }
}

Vec3 SurfaceUniformSampler::boundary_crossings(double u1, double u2, double u3, double u4) {
    const Vec3 dir = uniform_on_unit_sphere(u1, u2);
    Vec3 a, b;
    orthonormal_basis(dir, a, b);
    const Vec3 offset = uniform_on_unit_disc(u3, u4) * sphere_.radius;
    const double half_chord =
        std::sqrt(std::max(0.0, sphere_.radius * sphere_.radius - offset.x * offset.x - offset.y * offset.y));
    const Vec3 origin = sphere_.centre + a * offset.x + b * offset.y - dir * half_chord;
    crossings_.clear();
    if (!(half_chord > 0)) return dir;
    geometry_.all_hits(origin, dir, 2 * half_chord, hits_);
    for (const Hit& h : hits_)
        if (!is_hidden_seam(geometry_, h, eps_)) crossings_.push_back(h);
    return dir;
}

bool SurfaceUniformSampler::sample(UniformSource& uniforms, Candidate& out) {
    const double u1 = uniforms.next(), u2 = uniforms.next(), u3 = uniforms.next(), u4 = uniforms.next();
    const double u5 = uniforms.next();
    const Vec3 dir = boundary_crossings(u1, u2, u3, u4);
    crossing_bound_ = std::max(crossing_bound_, static_cast<int>(crossings_.size()));
    // u5 = 1 is possible; min() keeps j in [0, K).
    const int j = std::min(crossing_bound_ - 1, static_cast<int>(u5 * crossing_bound_));
    if (j >= static_cast<int>(crossings_.size())) return false;
    out = surface_candidate(geometry_, crossings_[static_cast<std::size_t>(j)], dir, eps_);
    return true;
}

}  // namespace massscene
