#include "massscene/deferred_points.h"

namespace massscene {

void DeferredPoints::add(const Vec3& point, const Vec3& normal, const Colour& colour) {
    entries_.push_back({point, normal, colour});
}

std::vector<Vec3> DeferredPoints::points() const {
    std::vector<Vec3> out;
    out.reserve(entries_.size());
    for (const DeferredPoint& e : entries_) out.push_back(e.point);
    return out;
}

}  // namespace massscene
