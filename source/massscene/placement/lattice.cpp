#include "massscene/placement/lattice.h"

#include <cmath>
#include <stdexcept>

namespace massscene {

namespace {

// Points on one axis; a quotient a rounding error above a whole number
// (3.0 / 0.1 = 30.000000000000004) does not add a cell.
std::int64_t axis_points(double extent, double spacing) {
    const double q = extent / spacing;
    const double n = std::ceil(q - 1e-9 * std::max(1.0, q));
    return n < 1 ? 1 : static_cast<std::int64_t>(n);
}

void check_spacing(double s) {
    if (!(s > 0) || !std::isfinite(s)) throw std::invalid_argument("grid spacing must be positive and finite");
}

}  // namespace

Lattice::Lattice(const Box& box, const Vec3& spacing, double jitter, Kind kind)
    : box_(box), spacing_(spacing), jitter_(jitter), kind_(kind) {
    check_spacing(spacing.x);
    check_spacing(spacing.z);
    if (kind == Kind::Volume) check_spacing(spacing.y);
    if (!(jitter >= 0 && jitter <= 1)) throw std::invalid_argument("jitter must lie in [0, 1]");
    const Vec3 d = box.diagonal();
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z))
        throw std::invalid_argument("the box is not finite");
    const double limit = 4.6e18;  // 2^62
    const double nx = std::ceil(d.x / spacing.x), nz = std::ceil(d.z / spacing.z);
    const double ny = kind == Kind::Volume ? std::ceil(d.y / spacing.y) : 1.0;
    if (!(std::max(nx, 1.0) * std::max(ny, 1.0) * std::max(nz, 1.0) < limit))
        throw std::invalid_argument("the grid has more than 2^62 points");
    n_[0] = axis_points(d.x, spacing.x);
    n_[1] = kind == Kind::Volume ? axis_points(d.y, spacing.y) : 1;
    n_[2] = axis_points(d.z, spacing.z);
}

Vec3 Lattice::point(std::int64_t i, std::int64_t j, std::int64_t k) const {
    const double y = kind_ == Kind::Volume ? box_.min.y + (j + 0.5) * spacing_.y : box_.max.y;
    return {box_.min.x + (i + 0.5) * spacing_.x, y, box_.min.z + (k + 0.5) * spacing_.z};
}

bool Lattice::next(UniformSource& uniforms, Vec3& out) {
    if (next_ >= size()) return false;
    const std::int64_t i = next_ % n_[0];
    const std::int64_t k = (next_ / n_[0]) % n_[2];
    const std::int64_t j = next_ / (n_[0] * n_[2]);
    ++next_;
    out = point(i, j, k);
    if (jitter_ > 0) {
        out.x += (uniforms.next() - 0.5) * jitter_ * spacing_.x;
        if (kind_ == Kind::Volume) out.y += (uniforms.next() - 0.5) * jitter_ * spacing_.y;
        out.z += (uniforms.next() - 0.5) * jitter_ * spacing_.z;
    }
    return true;
}

}  // namespace massscene
