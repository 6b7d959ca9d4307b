#include "massscene/placement/inside_sampler.h"

#include <gtest/gtest.h>

#include <cmath>

#include "massscene/testing/counting_uniform.h"
#include "massscene/testing/statistics.h"
#include "massscene/testing/test_shapes.h"

namespace massscene {
namespace {

using testing::chi_square_test;
using testing::CountingUniform;

// Share of a unit ball's volume with normalised height in [a, b] (a disc
// of area pi (1 - s^2) at height s).
double slab_share(double a, double b) {
    const auto g = [](double s) { return s - s * s * s / 3; };
    return (g(b) - g(a)) / (4.0 / 3.0);
}

TEST(InsideSampler, VolumeSharesOfASphere) {
    const testing::Sphere ball({0.3, -0.2, 1.0}, 1.2);
    const Box bounds = ball.bounds();
    CountingUniform uniforms(10);
    const int slabs = 20, shells = 10;
    const long wanted = 100000;
    std::vector<long> slab_counts(slabs, 0), shell_counts(shells, 0);
    long tries = 0, found = 0;
    Candidate c;
    while (found < wanted) {
        ++tries;
        if (!sample_inside(ball, bounds, uniforms, c)) continue;
        ++found;
        ASSERT_TRUE(ball.inside(c.point));
        ASSERT_EQ(c.normal, Vec3(0, 1, 0)) << "inside placement reports +y";
        ASSERT_EQ(c.part, nullptr);
        const Vec3 d = (c.point - ball.centre()) * (1 / ball.radius());
        ++slab_counts[std::min(slabs - 1, static_cast<int>((d.y + 1) / 2 * slabs))];
        ++shell_counts[std::min(shells - 1, static_cast<int>(std::pow(length(d), 3) * shells))];
    }
    EXPECT_EQ(uniforms.drawn(), kInsideUniformsPerTry * tries);

    std::vector<double> slab_p(slabs);
    for (int i = 0; i < slabs; ++i) slab_p[i] = slab_share(-1 + 2.0 * i / slabs, -1 + 2.0 * (i + 1) / slabs);
    const auto by_height = chi_square_test(slab_counts, slab_p);
    EXPECT_TRUE(by_height.passed()) << "volume by height: " << by_height.describe();
    const auto by_radius = chi_square_test(shell_counts, std::vector<double>(shells, 1.0 / shells));
    EXPECT_TRUE(by_radius.passed()) << "volume by equal-volume shells: " << by_radius.describe();

    const double acceptance = 3.14159265358979323846 / 6;  // ball / cube
    EXPECT_NEAR(found, tries * acceptance, testing::binomial_tolerance(tries, acceptance))
        << "tries are kept at the ball's share of the box";
}

}  // namespace
}  // namespace massscene

namespace massscene {
namespace {

// Volume of the lens where balls of radii a, b with centres d apart overlap.
double lens_volume(double a, double b, double d) {
    const double pi = 3.14159265358979323846;
    return pi * std::pow(a + b - d, 2) * (d * d + 2 * d * b - 3 * b * b + 2 * d * a + 6 * a * b - 3 * a * a) /
           (12 * d);
}

TEST(InsideSampler, CoverOfAnOverlappingUnionGivesTheVolumeShares) {
    // Two overlapping balls, the cover their two boxes (which overlap too).
    const testing::Sphere a({0, 0, 0}, 1.0), b({1.2, 0.4, 0}, 0.7);
    const testing::SphereUnion both(a, b);
    const BoxCover cover({a.bounds(), b.bounds()});
    testing::CountingUniform uniforms(13);
    const double pi = 3.14159265358979323846;
    const double va = 4 * pi / 3, vb = 4 * pi / 3 * 0.343;
    const double lens = lens_volume(1.0, 0.7, length(b.centre() - a.centre()));
    const double total = va + vb - lens;
    const std::vector<double> shares = {(va - lens) / total, (vb - lens) / total, lens / total};
    std::vector<long> counts(3, 0);
    long tries = 0, found = 0;
    Candidate c;
    while (found < 120000) {
        ++tries;
        if (!sample_inside_cover(both, cover, uniforms, c)) continue;
        ++found;
        const bool in_a = a.inside(c.point), in_b = b.inside(c.point);
        ASSERT_TRUE(in_a || in_b);
        ++counts[in_a && in_b ? 2 : in_a ? 0 : 1];
    }
    EXPECT_EQ(uniforms.drawn(), kInsideCoverUniformsPerTry * tries);
    const auto result = chi_square_test(counts, shares);
    EXPECT_TRUE(result.passed()) << "a only, b only, both: " << result.describe();
    // A try is kept with chance V(union) / sum of the boxes' volumes.
    const double acceptance = total / cover.total_volume();
    EXPECT_NEAR(found, tries * acceptance, testing::binomial_tolerance(tries, acceptance));
}

}  // namespace
}  // namespace massscene
