// The `avoid` stage of a layout: candidates near given points, or inside
// given objects, are unsuccessful.
//
// avoid POINTS distance D: the points go into a SpatialHash of cell D once,
// when the layout starts; a candidate strictly closer than D to one of them
// is refused (a distance of exactly D is allowed, as for min_distance). A
// query looks at 27 cells as min_distance's does: expected constant work
// per candidate, whatever the number of points.
//
// avoid OBJECT: a candidate inside the object (POV-Ray's inside test,
// through a Region) is refused.
#ifndef MASSSCENE_AVOID_FILTER_H
#define MASSSCENE_AVOID_FILTER_H

#include <memory>
#include <vector>

#include "massscene/spatial_hash.h"
#include "massscene/vec3.h"

namespace massscene {

// Something with an inside: the adapter's inside test on a POV-Ray object.
class Region {
  public:
    virtual ~Region() = default;
    virtual bool inside(const Vec3& p) const = 0;
};

class AvoidFilter {
  public:
    // Throws std::invalid_argument for a distance that is negative or not finite.
    void add_points(const std::vector<Vec3>& points, double distance);
    // The region must outlive the filter.
    void add_region(const Region& region);

    // True when no avoided point is closer than its distance and no region holds p.
    bool allows(const Vec3& p) const;

    bool empty() const { return hashes_.empty() && regions_.empty(); }

  private:
    std::vector<std::unique_ptr<SpatialHash>> hashes_;  // one per `avoid POINTS`
    std::vector<const Region*> regions_;
};

}  // namespace massscene

#endif  // MASSSCENE_AVOID_FILTER_H
