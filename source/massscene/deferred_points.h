// What a `deferred` layout keeps of each reference point until its macro
// runs (contract section 5): the layout first finds all its points, then
// calls the macro at each of them in index order with the whole set at hand.
// The point alone is what `into` publishes; the normal and the colour are
// what the macro's Normal and Colour parameters receive, found by placement
// while the object's hit was at hand.
#ifndef MASSSCENE_DEFERRED_POINTS_H
#define MASSSCENE_DEFERRED_POINTS_H

#include <cstddef>
#include <vector>

#include "massscene/vec3.h"

namespace massscene {

struct DeferredPoint {
    Vec3 point;
    Vec3 normal;
    Colour colour;
};

class DeferredPoints {
  public:
    // Appends point number size().
    void add(const Vec3& point, const Vec3& normal, const Colour& colour);

    std::size_t size() const { return entries_.size(); }
    bool empty() const { return entries_.empty(); }
    // Point i, 0 <= i < size(); throws std::out_of_range otherwise.
    const DeferredPoint& at(std::size_t i) const { return entries_.at(i); }

    // The points alone, in index order: what `into` declares.
    std::vector<Vec3> points() const;

    // Bytes stored per point, the vector's growth included: for planning.
    static constexpr double storage_per_point() { return 2.0 * sizeof(DeferredPoint); }

  private:
    std::vector<DeferredPoint> entries_;
};

}  // namespace massscene

#endif  // MASSSCENE_DEFERRED_POINTS_H
