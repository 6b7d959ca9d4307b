// Layout inside: points uniform in the object's volume, by rejection from
// its bounding box. Three uniforms per try.
#ifndef MASSSCENE_PLACEMENT_INSIDE_SAMPLER_H
#define MASSSCENE_PLACEMENT_INSIDE_SAMPLER_H

#include "massscene/placement/placement.h"
#include "massscene/uniform_source.h"

namespace massscene {

constexpr int kInsideUniformsPerTry = 3;

// A point uniform in `bounds`, kept if geometry.inside() holds; normal +y, no part.
bool sample_inside(const Geometry& geometry, const Box& bounds, UniformSource& uniforms, Candidate& out);

}  // namespace massscene

#endif  // MASSSCENE_PLACEMENT_INSIDE_SAMPLER_H
