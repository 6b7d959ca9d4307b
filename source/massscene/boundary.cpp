#include "massscene/boundary.h"

#include <algorithm>
#include <cmath>

namespace massscene {

double boundary_epsilon(const Box& bounds) {
    const double magnitude = std::max({std::fabs(bounds.min.x), std::fabs(bounds.min.y), std::fabs(bounds.min.z),
                                       std::fabs(bounds.max.x), std::fabs(bounds.max.y), std::fabs(bounds.max.z)});
    // 1e-9 relative still leaves ~7 significant bits between p and p +- eps.
    return std::max({1e-6 * length(bounds.diagonal()), 1e-9 * magnitude, 1e-12});
}

bool is_hidden_seam(const Geometry& geometry, const Hit& hit, double eps) {
    const Vec3 n = normalized(hit.normal);
    return geometry.inside(hit.point + n * eps) && geometry.inside(hit.point - n * eps);
}

Vec3 outward_normal(const Geometry& geometry, const Hit& hit, const Vec3& ray_dir, double eps) {
    const Vec3 n = normalized(hit.normal);
    const bool inside_ahead = geometry.inside(hit.point + n * eps);
    const bool inside_behind = geometry.inside(hit.point - n * eps);
    if (inside_ahead != inside_behind) return inside_ahead ? -n : n;
    return dot(n, ray_dir) < 0 ? n : -n;
}

bool first_boundary_hit(const Geometry& geometry, const Vec3& origin, const Vec3& unit_dir, double t_max,
                        double eps, Hit& out) {
    if (!geometry.first_hit(origin, unit_dir, t_max, out)) return false;
    if (!is_hidden_seam(geometry, out, eps)) return true;
    std::vector<Hit> hits;
    geometry.all_hits(origin, unit_dir, t_max, hits);
    const auto boundary = std::find_if(hits.begin(), hits.end(),
                                       [&](const Hit& h) { return !is_hidden_seam(geometry, h, eps); });
    if (boundary == hits.end()) return false;
    out = *boundary;
    return true;
}

}  // namespace massscene
