#include "massscene/placement/placement.h"

#include "massscene/boundary.h"

namespace massscene {

Candidate surface_candidate(const Geometry& geometry, const Hit& hit, const Vec3& ray_dir, double eps) {
    return {hit.point, outward_normal(geometry, hit, ray_dir, eps), hit.part, ray_dir};
}

}  // namespace massscene
