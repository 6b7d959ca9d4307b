#include "massscene/placement/box_cover.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "massscene/placement/sampling.h"

namespace massscene {

namespace {

double volume(const Box& b) {
    const Vec3 d = b.diagonal();
    return d.x * d.y * d.z;
}

std::vector<double> volumes(const std::vector<Box>& boxes) {
    std::vector<double> v;
    for (const Box& b : boxes) v.push_back(volume(b));
    return v;
}

double axis(const Vec3& v, int a) { return a == 0 ? v.x : a == 1 ? v.y : v.z; }

std::vector<Box> checked_solid_boxes(std::vector<Box> boxes) {
    std::vector<Box> solid;
    for (const Box& b : boxes) {
        for (int a = 0; a < 3; ++a)
            if (!std::isfinite(axis(b.min, a)) || !std::isfinite(axis(b.max, a)) || !(axis(b.min, a) <= axis(b.max, a)))
                throw std::invalid_argument("a cover's boxes must be finite with min <= max");
        if (volume(b) > 0) solid.push_back(b);
    }
    if (solid.empty()) throw std::invalid_argument("a cover needs a box of positive volume");
    return solid;
}

}  // namespace

BoxCover::BoxCover(std::vector<Box> boxes) : boxes_(checked_solid_boxes(std::move(boxes))), choice_(volumes(boxes_)) {
    extent_ = boxes_.front();
    for (const Box& b : boxes_) {
        extent_.min = {std::min(extent_.min.x, b.min.x), std::min(extent_.min.y, b.min.y),
                       std::min(extent_.min.z, b.min.z)};
        extent_.max = {std::max(extent_.max.x, b.max.x), std::max(extent_.max.y, b.max.y),
                       std::max(extent_.max.z, b.max.z)};
    }
    // About as many cells as boxes, shaped like the extent, so a query
    // looks at a few boxes; one cell for a handful of boxes.
    const Vec3 d = extent_.diagonal();
    const double target = std::max(1.0, static_cast<double>(boxes_.size()));
    const double v = std::max(d.x, 1e-300) * std::max(d.y, 1e-300) * std::max(d.z, 1e-300);
    const double side = std::cbrt(v / target);
    for (int a = 0; a < 3; ++a)
        cells_[a] = std::clamp(static_cast<int>(std::ceil(axis(d, a) / side)), 1, 256);
    const std::size_t n_cells = static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2];
    std::vector<std::size_t> count(n_cells + 1, 0);
    const auto for_cells = [&](const Box& b, auto&& visit) {
        const int x0 = cell_of(b.min.x, 0), x1 = cell_of(b.max.x, 0);
        const int y0 = cell_of(b.min.y, 1), y1 = cell_of(b.max.y, 1);
        const int z0 = cell_of(b.min.z, 2), z1 = cell_of(b.max.z, 2);
        for (int z = z0; z <= z1; ++z)
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x)
                    visit((static_cast<std::size_t>(z) * cells_[1] + y) * cells_[0] + x);
    };
    for (const Box& b : boxes_) for_cells(b, [&](std::size_t c) { ++count[c + 1]; });
    for (std::size_t c = 0; c < n_cells; ++c) count[c + 1] += count[c];
    cell_start_ = count;
    cell_boxes_.resize(count.back());
    for (std::size_t i = 0; i < boxes_.size(); ++i) for_cells(boxes_[i], [&](std::size_t c) { cell_boxes_[count[c]++] = i; });
}

int BoxCover::cell_of(double v, int a) const {
    const double lo = axis(extent_.min, a), span = axis(extent_.max, a) - lo;
    if (!(span > 0)) return 0;
    const double f = (v - lo) / span * cells_[a];
    return std::clamp(static_cast<int>(std::floor(f)), 0, cells_[a] - 1);
}

int BoxCover::count_containing(const Vec3& p) const {
    if (p.x < extent_.min.x || p.y < extent_.min.y || p.z < extent_.min.z || p.x > extent_.max.x ||
        p.y > extent_.max.y || p.z > extent_.max.z)
        return 0;
    const std::size_t c =
        (static_cast<std::size_t>(cell_of(p.z, 2)) * cells_[1] + cell_of(p.y, 1)) * cells_[0] + cell_of(p.x, 0);
    int m = 0;
    for (std::size_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const Box& b = boxes_[cell_boxes_[k]];
        m += p.x >= b.min.x && p.x <= b.max.x && p.y >= b.min.y && p.y <= b.max.y && p.z >= b.min.z &&
             p.z <= b.max.z;
    }
    return m;
}

bool BoxCover::draw(double u_box, double u1, double u2, double u3, double u_keep, Vec3& out) const {
    const Box& b = boxes_[choice_.draw(u_box)];
    out = uniform_in_box(b, u1, u2, u3);
    // Rounding must not put the point outside its own box.
    out = {std::clamp(out.x, b.min.x, b.max.x), std::clamp(out.y, b.min.y, b.max.y), std::clamp(out.z, b.min.z, b.max.z)};
    // A point of a box is in its own cell's list (cells are closed on the
    // same rounding), so m >= 1; keep with probability 1/m.
    const int m = std::max(1, count_containing(out));
    return u_keep * m < 1 || m == 1;
}

}  // namespace massscene
