#include "massscene/placement/sampling.h"

#include <gtest/gtest.h>

#include "massscene/testing/statistics.h"
#include "massscene/uniform_source.h"

namespace massscene {
namespace {

TEST(Sampling, SphereIsUnitAndUniformInZ) {
    SplitMix64Uniform rng(1);
    const int bins = 20, draws = 200000;
    std::vector<long> counts(bins, 0);
    for (int k = 0; k < draws; ++k) {
        const Vec3 p = uniform_on_unit_sphere(rng.next(), rng.next());
        ASSERT_NEAR(length(p), 1.0, 1e-12);
        ++counts[std::min(bins - 1, static_cast<int>((p.z + 1) / 2 * bins))];
    }
    const auto result = testing::chi_square_test(counts, std::vector<double>(bins, 1.0 / bins));
    EXPECT_TRUE(result.passed()) << "z on a uniform sphere is uniform: " << result.describe();
}

TEST(Sampling, DiscAreaShares) {
    SplitMix64Uniform rng(2);
    const int rings = 10, draws = 100000;
    std::vector<long> counts(rings, 0);
    for (int k = 0; k < draws; ++k) {
        const Vec3 p = uniform_on_unit_disc(rng.next(), rng.next());
        const double r2 = p.x * p.x + p.y * p.y;
        ASSERT_LE(r2, 1.0 + 1e-15);
        ++counts[std::min(rings - 1, static_cast<int>(r2 * rings))];  // equal-area rings
    }
    const auto result = testing::chi_square_test(counts, std::vector<double>(rings, 1.0 / rings));
    EXPECT_TRUE(result.passed()) << result.describe();
}

TEST(Sampling, BasisIsOrthonormal) {
    SplitMix64Uniform rng(3);
    for (int k = 0; k < 1000; ++k) {
        Vec3 n = uniform_on_unit_sphere(rng.next(), rng.next());
        if (k == 0) n = {0, 0, -1};  // the branch point of the construction
        Vec3 a, b;
        orthonormal_basis(n, a, b);
        EXPECT_NEAR(length(a), 1.0, 1e-12);
        EXPECT_NEAR(length(b), 1.0, 1e-12);
        EXPECT_NEAR(dot(a, b), 0.0, 1e-12);
        EXPECT_NEAR(dot(a, n), 0.0, 1e-12);
        EXPECT_NEAR(dot(b, n), 0.0, 1e-12);
    }
}

TEST(Sampling, BoxAndBoundingSphere) {
    const Box box{{-1, 2, 3}, {1, 4, 7}};
    EXPECT_EQ(uniform_in_box(box, 0, 0, 0), box.min);
    EXPECT_EQ(uniform_in_box(box, 1, 1, 1), box.max);
    const Sphere3 s = bounding_sphere(box);
    EXPECT_EQ(s.centre, box.centre());
    EXPECT_GT(s.radius, length(box.max - s.centre)) << "corners must lie strictly inside";
    EXPECT_LT(s.radius, 1.01 * length(box.max - s.centre));
}

}  // namespace
}  // namespace massscene
