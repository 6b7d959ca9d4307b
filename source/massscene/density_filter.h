// The `density` stage of a layout: thinning candidates by a field d(P).
//
// A candidate at P is kept with probability clamp(d(P), 0, 1), by one
// uniform u per candidate, always drawn: kept iff d >= 1 or u < d. Thinning
// a sample whose density is the placement's measure mu gives accepted
// points with density proportional to d mu, exactly (independent thinning
// of independent draws), and a Poisson process of intensity R mu becomes
// one of intensity R d mu.
#ifndef MASSSCENE_DENSITY_FILTER_H
#define MASSSCENE_DENSITY_FILTER_H

#include "massscene/uniform_source.h"
#include "massscene/vec3.h"

namespace massscene {

// A density field: a POV-Ray function or a pigment's grey value in the
// parser, any callable in tests. Values outside [0, 1] are clamped; NaN counts as 0.
class DensityField {
  public:
    virtual ~DensityField() = default;
    virtual double at(const Vec3& p) const = 0;
};

constexpr int kDensityUniformsPerCandidate = 1;

// clamp(d, 0, 1), NaN as 0.
double clamp_density(double d);

// Draws one uniform; true when the candidate at p is kept.
bool keep_by_density(const DensityField& field, const Vec3& p, UniformSource& uniforms);

}  // namespace massscene

#endif  // MASSSCENE_DENSITY_FILTER_H
