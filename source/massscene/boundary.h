// What "surface" means for layouts: the boundary of the object's solid, as
// merge has it. A union member's surface lying inside another member is a
// hidden seam, not surface; surfaces without an inside (disc, triangle) are
// kept, and their normal faces the side the ray came from.
#ifndef MASSSCENE_BOUNDARY_H
#define MASSSCENE_BOUNDARY_H

#include <cstddef>
#include <vector>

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

// Whether the points outside `bounds` belong to the solid (an inverse
// object): the same for all of them, so one inside test answers it.
bool solid_outside_bounds(const Geometry& geometry, const Box& bounds);

// Unit normal with dot(n, ray_dir) < 0.
Vec3 normal_facing_ray(const Hit& hit, const Vec3& ray_dir);

// first_boundary_hit() and outward_normal() for a ray starting outside the
// bounds. When that region is not solid (solid_outside false, as for any
// object that is not inverse) the first hit can be no seam — the ray reached
// it through empty space — and the ray enters the solid there or the
// surface has no inside: the outward normal faces the ray. No inside test.
bool first_boundary_hit_from_outside(const Geometry& geometry, const Vec3& origin, const Vec3& unit_dir,
                                     double t_max, double eps, bool solid_outside, Hit& out, Vec3& outward);

// Seams and outward normals along one line, from the inside state of the
// segments between consecutive hits rather than two probes per hit: a ray
// from outside the solid crosses the boundary exactly where that state
// changes, so hit i (0-based, of m sorted hits) is
//   - a hidden seam when the segments before and after it are both inside;
//   - boundary with the outward normal facing the ray when the segment after
//     it is inside (the ray enters), against it when the one before is;
//   - a surface without an inside when both are outside (kept, facing the ray).
// Segment 0 and segment m lie outside the bounds (state `outside_state`);
// inner segment states are probed at their midpoints on demand, once each.
// Hits closer together than 2 eps have no midpoint to probe: they are
// classified with is_hidden_seam() and outward_normal() instead.
class LineCrossings {
  public:
    LineCrossings(const Geometry& geometry, double eps, bool outside_state);
    // The same, already reset() to a line.
    LineCrossings(const Geometry& geometry, const std::vector<Hit>& hits, const Vec3& unit_dir, double eps,
                  bool outside_state);

    // Starts on a line: hits sorted by t, of a line from outside the bounds
    // along `unit_dir` to a point outside the bounds. hits must outlive the
    // use; the state buffer is reused from line to line.
    void reset(const std::vector<Hit>& hits, const Vec3& unit_dir);

    std::size_t size() const { return hits_->size(); }
    bool is_seam(std::size_t i);
    // Outward unit normal of a hit that is not a seam.
    Vec3 outward_normal(std::size_t i);

  private:
    bool segment_inside(std::size_t s);  // s in [0, m]
    bool too_close(std::size_t i) const;  // hit i has a neighbour within 2 eps

    const Geometry& geometry_;
    const std::vector<Hit>* hits_ = nullptr;
    Vec3 dir_;
    double eps_;
    bool outside_state_;
    std::vector<signed char> state_;  // -1 unknown, 0 outside, 1 inside
};

}  // namespace massscene

#endif  // MASSSCENE_BOUNDARY_H
