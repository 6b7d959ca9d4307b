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

bool solid_outside_bounds(const Geometry& geometry, const Box& bounds) {
    const Vec3 d = bounds.diagonal();
    return geometry.inside(bounds.max + d + Vec3(1, 1, 1));
}

Vec3 normal_facing_ray(const Hit& hit, const Vec3& ray_dir) {
    const Vec3 n = normalized(hit.normal);
    return dot(n, ray_dir) < 0 ? n : -n;
}

bool first_boundary_hit_from_outside(const Geometry& geometry, const Vec3& origin, const Vec3& unit_dir,
                                     double t_max, double eps, bool solid_outside, Hit& out, Vec3& outward) {
    if (solid_outside) {
        if (!first_boundary_hit(geometry, origin, unit_dir, t_max, eps, out)) return false;
        outward = outward_normal(geometry, out, unit_dir, eps);
        return true;
    }
    if (!geometry.first_hit(origin, unit_dir, t_max, out)) return false;
    outward = normal_facing_ray(out, unit_dir);
    return true;
}

LineCrossings::LineCrossings(const Geometry& geometry, double eps, bool outside_state)
    : geometry_(geometry), eps_(eps), outside_state_(outside_state) {}

LineCrossings::LineCrossings(const Geometry& geometry, const std::vector<Hit>& hits, const Vec3& unit_dir,
                             double eps, bool outside_state)
    : LineCrossings(geometry, eps, outside_state) {
    reset(hits, unit_dir);
}

void LineCrossings::reset(const std::vector<Hit>& hits, const Vec3& unit_dir) {
    hits_ = &hits;
    dir_ = unit_dir;
    state_.assign(hits.size() + 1, -1);
}

bool LineCrossings::too_close(std::size_t i) const {
    const std::vector<Hit>& hits = *hits_;
    return (i > 0 && hits[i].t - hits[i - 1].t < 2 * eps_) ||
           (i + 1 < hits.size() && hits[i + 1].t - hits[i].t < 2 * eps_);
}

bool LineCrossings::segment_inside(std::size_t s) {
    const std::vector<Hit>& hits = *hits_;
    if (s == 0 || s == hits.size()) return outside_state_;
    if (state_[s] < 0) state_[s] = geometry_.inside((hits[s - 1].point + hits[s].point) * 0.5) ? 1 : 0;
    return state_[s] == 1;
}

bool LineCrossings::is_seam(std::size_t i) {
    if (too_close(i)) return is_hidden_seam(geometry_, (*hits_)[i], eps_);
    return segment_inside(i) && segment_inside(i + 1);
}

Vec3 LineCrossings::outward_normal(std::size_t i) {
    if (too_close(i)) return massscene::outward_normal(geometry_, (*hits_)[i], dir_, eps_);
    const bool before = segment_inside(i), after = segment_inside(i + 1);
    const Vec3 facing = normal_facing_ray((*hits_)[i], dir_);
    return (before && !after) ? -facing : facing;
}

}  // namespace massscene
