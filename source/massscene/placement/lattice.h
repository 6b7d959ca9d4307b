// Regular layouts, `grid SPACING [jitter J]`: candidates at lattice points
// instead of random ones.
//
// The lattice starts at the box's minimum corner plus half a spacing on each
// axis and covers the box: axis i has n_i = max(1, ceil(extent_i / S_i))
// points min_i + (k + 1/2) S_i, k = 0 .. n_i - 1, the centres of cells of
// side S_i that tile a region holding the box (the last cell may stick out).
// A face lattice (on_top) has the x and z axes only. Points come in lattice
// order: x fastest, then z, then y.
//
// `jitter J` moves each point by an offset uniform in [-J S_i/2, +J S_i/2]
// on each axis: three uniforms per volume point, two per face point, none
// without jitter. With J = 1 a point is uniform in its cell (stratified
// sampling); with J < 1 it stays in the middle J-th of its cell.
#ifndef MASSSCENE_PLACEMENT_LATTICE_H
#define MASSSCENE_PLACEMENT_LATTICE_H

#include <cstdint>

#include "massscene/uniform_source.h"
#include "massscene/vec3.h"

namespace massscene {

class Lattice {
  public:
    enum class Kind { Volume, Face };  // Face: x and z; the points' y is box.max.y

    // Throws std::invalid_argument for a spacing that is not positive and
    // finite (on the axes the kind uses), jitter outside [0, 1], a box that
    // is not finite, or more than 2^62 points.
    Lattice(const Box& box, const Vec3& spacing, double jitter, Kind kind);

    // The next point in lattice order, jittered; false once all were drawn.
    bool next(UniformSource& uniforms, Vec3& point);

    // Points per axis (1 on y for a face lattice), and their product.
    std::int64_t points_x() const { return n_[0]; }
    std::int64_t points_y() const { return n_[1]; }
    std::int64_t points_z() const { return n_[2]; }
    std::int64_t size() const { return n_[0] * n_[1] * n_[2]; }
    std::int64_t drawn() const { return next_; }

    // The unjittered lattice point with indices (i, j, k) on x, y, z.
    Vec3 point(std::int64_t i, std::int64_t j, std::int64_t k) const;

    // Uniforms drawn per point.
    int uniforms_per_point() const { return jitter_ > 0 ? (kind_ == Kind::Volume ? 3 : 2) : 0; }

  private:
    Box box_;
    Vec3 spacing_;
    double jitter_;
    Kind kind_;
    std::int64_t n_[3];
    std::int64_t next_ = 0;
};

}  // namespace massscene

#endif  // MASSSCENE_PLACEMENT_LATTICE_H
