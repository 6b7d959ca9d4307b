// Layout on top: rays straight down (-y) from points uniform over the top
// face of the bounding box; the first boundary hit is the point, so points
// are uniform over the area seen from above. Two uniforms per try.
#ifndef MASSSCENE_PLACEMENT_ON_TOP_SAMPLER_H
#define MASSSCENE_PLACEMENT_ON_TOP_SAMPLER_H

#include "massscene/placement/placement.h"
#include "massscene/uniform_source.h"

namespace massscene {

constexpr int kOnTopUniformsPerTry = 2;

bool sample_on_top(const Geometry& geometry, const Box& bounds, UniformSource& uniforms, Candidate& out);

// The same, with solid_outside_bounds(geometry, bounds) computed once by the caller.
bool sample_on_top(const Geometry& geometry, const Box& bounds, UniformSource& uniforms, bool solid_outside,
                   Candidate& out);

}  // namespace massscene

#endif  // MASSSCENE_PLACEMENT_ON_TOP_SAMPLER_H
