#include "massscene/placement/surface_chord_sampler.h"

#include <gtest/gtest.h>

#include <cmath>

#include "massscene/testing/counting_uniform.h"
#include "massscene/testing/statistics.h"
#include "massscene/testing/test_shapes.h"

namespace massscene {
namespace {

using testing::CountingUniform;

TEST(SurfaceChordSampler, UniformOnASphere) {
    // Rotational symmetry about the centre makes the chord method exact here.
    const testing::Sphere ball({-2.0, 0.5, 3.0}, 1.5);
    CountingUniform uniforms(30);
    const int bands = 10, sectors = 8;
    std::vector<long> counts(bands * sectors, 0);
    long tries = 0, found = 0;
    Candidate c;
    while (found < 80000) {
        ++tries;
        if (!sample_surface_chord(ball, ball.bounds(), uniforms, c)) continue;
        ++found;
        const Vec3 d = (c.point - ball.centre()) * (1 / ball.radius());
        ASSERT_NEAR(length(d), 1.0, 1e-9) << "the point must lie on the sphere";
        ASSERT_NEAR(dot(c.normal, d), 1.0, 1e-9) << "normal must point out";
        ASSERT_LT(dot(c.normal, c.ray_dir), 0) << "the first hit is an entry";
        ++counts[testing::sphere_cell(d.x, d.y, d.z, bands, sectors)];
    }
    EXPECT_EQ(uniforms.drawn(), kChordUniformsPerTry * tries);
    const auto result = testing::chi_square_test(counts, std::vector<double>(counts.size(), 1.0 / counts.size()));
    EXPECT_TRUE(result.passed()) << result.describe();
}

TEST(SurfaceChordSampler, PointsLieOnABoxSurface) {
    const Box box{{0, 0, 0}, {1, 2, 3}};
    const testing::AxisBox shape(box);
    CountingUniform uniforms(31);
    Candidate c;
    int found = 0;
    while (found < 5000) {
        if (!sample_surface_chord(shape, box, uniforms, c)) continue;
        ++found;
        const Vec3& p = c.point;
        const double on_face = std::min({std::fabs(p.x), std::fabs(p.x - 1), std::fabs(p.y), std::fabs(p.y - 2),
                                         std::fabs(p.z), std::fabs(p.z - 3)});
        ASSERT_LT(on_face, 1e-9) << "point must lie on a face";
        ASSERT_GT(dot(c.normal, p - box.centre()), 0) << "normal must point out";
    }
}

}  // namespace
}  // namespace massscene
