#include "massscene/placement/surface_probe_sampler.h"

#include <gtest/gtest.h>

#include <cmath>

#include "massscene/testing/counting_uniform.h"
#include "massscene/testing/statistics.h"
#include "massscene/testing/test_shapes.h"

namespace massscene {
namespace {

using testing::CountingUniform;

TEST(SurfaceProbeSampler, DefaultRadiusIsAFiftiethOfTheDiagonal) {
    EXPECT_DOUBLE_EQ(default_probe_radius({{0, 0, 0}, {3, 4, 0}}), 0.1);
}

TEST(SurfaceProbeSampler, UniformOnASphere) {
    const testing::Sphere ball({0.5, 0.5, -1.0}, 1.0);
    CountingUniform uniforms(40);
    const int bands = 10, sectors = 8;
    std::vector<long> counts(bands * sectors, 0);
    long tries = 0, found = 0;
    const double radius = default_probe_radius(ball.bounds());
    Candidate c;
    while (found < 60000) {
        ++tries;
        if (!sample_surface_probe(ball, ball.bounds(), uniforms, 0.0, c)) continue;
        ++found;
        const Vec3 d = c.point - ball.centre();
        ASSERT_NEAR(length(d), 1.0, 1e-9) << "the point must lie on the sphere";
        ASSERT_NEAR(dot(c.normal, d), 1.0, 1e-9) << "normal must point out, whichever way the probe travelled";
        ++counts[testing::sphere_cell(d.x, d.y, d.z, bands, sectors)];
    }
    EXPECT_EQ(uniforms.drawn(), kProbeUniformsPerTry * tries);
    const auto result = testing::chi_square_test(counts, std::vector<double>(counts.size(), 1.0 / counts.size()));
    EXPECT_TRUE(result.passed()) << "R = " << radius << ": " << result.describe();
}

TEST(SurfaceProbeSampler, BoxFacesOnTheBoundsGetTheirShare) {
    // Every face of a box lies on its bounds, where probes from a box-bound
    // centre would only reach from one side.
    const Box box{{0, 0, 0}, {1, 2, 3}};
    const testing::AxisBox shape(box);
    CountingUniform uniforms(41);
    std::vector<long> counts(3, 0);  // faces normal to x, y, z
    long found = 0;
    Candidate c;
    while (found < 30000) {
        if (!sample_surface_probe(shape, box, uniforms, 0.05, c)) continue;
        ++found;
        const int axis = std::fabs(c.normal.x) > 0.5 ? 0 : std::fabs(c.normal.y) > 0.5 ? 1 : 2;
        ++counts[axis];
    }
    const double x_faces = 2 * 2 * 3, y_faces = 2 * 1 * 3, z_faces = 2 * 1 * 2;
    const double total = x_faces + y_faces + z_faces;
    const auto result = testing::chi_square_test(counts, {x_faces / total, y_faces / total, z_faces / total});
    EXPECT_TRUE(result.passed()) << result.describe();
}

}  // namespace
}  // namespace massscene
