#include "massscene/avoid_filter.h"

#include <cmath>
#include <stdexcept>

namespace massscene {

void AvoidFilter::add_points(const std::vector<Vec3>& points, double distance) {
    if (!(distance >= 0) || !std::isfinite(distance))
        throw std::invalid_argument("avoid distance must be finite and >= 0");
    if (distance == 0 || points.empty()) return;  // nothing is strictly closer than 0
    if (points.size() > SpatialHash::kMaxPoints) throw std::invalid_argument("too many points to avoid");
    auto hash = std::make_unique<SpatialHash>(distance);
    for (const Vec3& p : points) hash->insert(p);
    hashes_.push_back(std::move(hash));
}

void AvoidFilter::add_region(const Region& region) { regions_.push_back(&region); }

bool AvoidFilter::allows(const Vec3& p) const {
    for (const auto& hash : hashes_)
        if (hash->has_point_within(p)) return false;
    for (const Region* region : regions_)
        if (region->inside(p)) return false;
    return true;
}

}  // namespace massscene
