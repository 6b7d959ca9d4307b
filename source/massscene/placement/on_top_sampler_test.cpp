#include "massscene/placement/on_top_sampler.h"

#include <gtest/gtest.h>

#include <cmath>

#include "massscene/testing/counting_uniform.h"
#include "massscene/testing/statistics.h"
#include "massscene/testing/test_shapes.h"

namespace massscene {
namespace {

using testing::chi_square_test;
using testing::CountingUniform;

constexpr double kPi = 3.14159265358979323846;

TEST(OnTopSampler, FootprintUniformAndTopmostOnASphere) {
    const testing::Sphere ball({1.0, 2.0, -1.0}, 0.8);
    const testing::FlippedNormals shape(ball);  // orientation must not come from the raw normal
    CountingUniform uniforms(20);
    const int rings = 10, sectors = 8;
    const long wanted = 80000;
    std::vector<long> counts(rings * sectors, 0);
    long tries = 0, found = 0;
    Candidate c;
    while (found < wanted) {
        ++tries;
        if (!sample_on_top(shape, shape.bounds(), uniforms, c)) continue;
        ++found;
        const Vec3 d = c.point - ball.centre();
        const double rho2 = (d.x * d.x + d.z * d.z) / (ball.radius() * ball.radius());
        ASSERT_NEAR(d.y, ball.radius() * std::sqrt(std::max(0.0, 1 - rho2)), 1e-9)
            << "the point must be the topmost hit";
        ASSERT_NEAR(length(c.normal), 1.0, 1e-12);
        ASSERT_NEAR(dot(c.normal, d * (1 / ball.radius())), 1.0, 1e-9) << "normal must point out of the ball";
        ASSERT_EQ(c.ray_dir, Vec3(0, -1, 0));
        const int ring = std::min(rings - 1, static_cast<int>(rho2 * rings));
        const int sector = std::min(sectors - 1, static_cast<int>((std::atan2(d.z, d.x) + kPi) / (2 * kPi) * sectors));
        ++counts[ring * sectors + sector];
    }
    EXPECT_EQ(uniforms.drawn(), kOnTopUniformsPerTry * tries);
    const auto result = chi_square_test(counts, std::vector<double>(counts.size(), 1.0 / counts.size()));
    EXPECT_TRUE(result.passed()) << "footprint over equal-area cells: " << result.describe();
    EXPECT_NEAR(found, tries * kPi / 4, testing::binomial_tolerance(tries, kPi / 4))
        << "hits happen over the disc's share of the top face";
}

TEST(OnTopSampler, CupShowsRimAndFloorFromAbove) {
    const testing::OpenCup cup(0.6, 1.0, 1.5, 0.2);
    CountingUniform uniforms(21);
    long found = 0, floor = 0;
    Candidate c;
    while (found < 50000) {
        if (!sample_on_top(cup, cup.bounds(), uniforms, c)) continue;
        ++found;
        const double rho = std::hypot(c.point.x, c.point.z);
        const bool over_floor = rho < cup.inner();
        floor += over_floor;
        ASSERT_NEAR(c.point.y, over_floor ? cup.base() : cup.height(), 1e-9)
            << "the first hit from above at radius " << rho;
        ASSERT_NEAR(c.normal.y, 1.0, 1e-12) << "floor and rim face up";
    }
    const double floor_share = cup.inner() * cup.inner() / (cup.outer() * cup.outer());
    EXPECT_NEAR(floor, found * floor_share, testing::binomial_tolerance(found, floor_share));
}

}  // namespace
}  // namespace massscene
