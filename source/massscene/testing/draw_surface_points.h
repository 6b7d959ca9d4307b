// Draws points from a surface sampler until `wanted` are found, checking
// each (a unit normal, then `check`); returns the tries used.
#ifndef MASSSCENE_TESTING_DRAW_SURFACE_POINTS_H
#define MASSSCENE_TESTING_DRAW_SURFACE_POINTS_H

#include <gtest/gtest.h>

#include "massscene/placement/placement.h"
#include "massscene/uniform_source.h"
#include "massscene/vec3.h"

namespace massscene::testing {

template <typename Sampler, typename Check>
long draw_surface_points(Sampler& sampler, UniformSource& uniforms, long wanted, Check check) {
    long tries = 0, found = 0;
    Candidate c;
    while (found < wanted) {
        ++tries;
        if (!sampler.sample(uniforms, c)) continue;
        ++found;
        EXPECT_NEAR(length(c.normal), 1.0, 1e-12);
        check(c);
    }
    return tries;
}

}  // namespace massscene::testing

#endif  // MASSSCENE_TESTING_DRAW_SURFACE_POINTS_H
