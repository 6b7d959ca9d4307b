// The narrow view of a scene object that the layout engine needs; the
// parser glue implements it on POV-Ray's ObjectPtr.
#ifndef MASSSCENE_GEOMETRY_H
#define MASSSCENE_GEOMETRY_H

#include <vector>

#include "massscene/vec3.h"

namespace massscene {

struct Hit {
    double t = 0;
    Vec3 point;
    Vec3 normal;               // raw normal from the shape, not oriented, maybe not unit
    const void* part = nullptr;  // opaque: which primitive was hit (for its texture)
};

class Geometry {
  public:
    virtual ~Geometry() = default;

    // Finite bounds of the whole object.
    virtual Box bounds() const = 0;
    // POV-Ray's inside test.
    virtual bool inside(const Vec3& p) const = 0;
    // Nearest hit with 0 < t <= t_max.
    virtual bool first_hit(const Vec3& origin, const Vec3& unit_dir, double t_max, Hit& out) const = 0;
    // All hits with 0 < t <= t_max, sorted by t; out is overwritten.
    virtual void all_hits(const Vec3& origin, const Vec3& unit_dir, double t_max, std::vector<Hit>& out) const = 0;
    // Pigment colour at p, without lighting; part may be null (inside placement).
    virtual Colour colour(const Vec3& p, const void* part) const = 0;
};

}  // namespace massscene

#endif  // MASSSCENE_GEOMETRY_H
