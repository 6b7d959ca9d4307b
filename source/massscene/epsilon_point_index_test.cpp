#include "massscene/epsilon_point_index.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "massscene/uniform_source.h"

namespace massscene {
namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

// Upstream's rule, by brute force: the latest point of the group within
// epsilon per component, the difference taken in Scalar.
template <typename Scalar, int Dim>
int brute_force_find(const std::vector<std::array<Scalar, Dim>>& points, const std::vector<std::uint32_t>& groups,
                     const std::array<Scalar, Dim>& q, std::uint32_t group) {
    for (int k = static_cast<int>(points.size()) - 1; k >= 0; --k) {
        if (groups[k] != group) continue;
        bool near = true;
        for (int i = 0; i < Dim; ++i) {
            const Scalar d = points[k][i] - q[i];
            near = near && std::fabs(d) < kEpsilon;
        }
        if (near) return k;
    }
    return -1;
}

// Adds each query that finds nothing, as POV-Ray's mesh does, and also every
// fifth one that does (so several points can match one query); compares
// every answer with brute force.
template <typename Scalar, int Dim, typename Draw>
void expect_matches_brute_force(Draw draw, int queries, std::uint32_t groups, std::uint64_t seed) {
    SplitMix64Uniform rng(seed);
    EpsilonPointIndex<Scalar, Dim> index(kEpsilon);
    std::vector<std::array<Scalar, Dim>> points;
    std::vector<std::uint32_t> point_groups;
    int found = 0;
    for (int k = 0; k < queries; ++k) {
        std::array<Scalar, Dim> q;
        for (int i = 0; i < Dim; ++i) q[i] = draw(rng);
        const std::uint32_t group = static_cast<std::uint32_t>(rng.next() * groups);
        const int expected = brute_force_find<Scalar, Dim>(points, point_groups, q, group);
        ASSERT_EQ(index.find(q, group), expected) << "query " << k << " of group " << group << ", q[0] = " << q[0]
                                                  << ", with " << points.size() << " points";
        if (expected >= 0) ++found;
        if (expected < 0 || k % 5 == 0) {
            ASSERT_EQ(index.add(q, group), static_cast<int>(points.size()));
            points.push_back(q);
            point_groups.push_back(group);
        }
    }
    EXPECT_EQ(index.size(), points.size());
    EXPECT_GT(found, queries / 10) << "the draws should repeat points often enough to test matching";
    EXPECT_GE(queries - found, 100) << "and new points often enough";
}

// Coordinates on a coarse lattice, so that points repeat exactly.
TEST(EpsilonPointIndex, RepeatedLatticePoints) {
    auto lattice = [](SplitMix64Uniform& rng) { return static_cast<float>(std::floor(rng.next() * 6.0) * 0.37 - 1.0); };
    expect_matches_brute_force<float, 3>(lattice, 3000, 1, 1);
    expect_matches_brute_force<float, 3>(lattice, 3000, 3, 2);
}

// Near zero distinct floats lie closer than epsilon: values a few epsilon
// apart, across cell boundaries and zero, must match as upstream's test says.
TEST(EpsilonPointIndex, TinyValuesAcrossCells) {
    auto tiny = [](SplitMix64Uniform& rng) { return static_cast<float>((std::floor(rng.next() * 40.0) - 20.0) * 0.3e-10); };
    expect_matches_brute_force<float, 3>(tiny, 4000, 1, 3);
    expect_matches_brute_force<float, 3>(tiny, 4000, 2, 4);
    auto tiny_double = [](SplitMix64Uniform& rng) { return (std::floor(rng.next() * 100.0) - 50.0) * 0.45e-10; };
    expect_matches_brute_force<double, 2>(tiny_double, 3000, 1, 5);
}

// Mixed: ordinary, tiny and huge components in one point.
TEST(EpsilonPointIndex, MixedMagnitudes) {
    auto mixed = [](SplitMix64Uniform& rng) {
        const double u = rng.next();
        const double v = std::floor(rng.next() * 8.0);
        if (u < 0.3) return static_cast<float>(v * 0.6e-10);
        if (u < 0.6) return static_cast<float>(v * 1e30);
        return static_cast<float>(v * 0.25 + 3.0);
    };
    expect_matches_brute_force<float, 3>(mixed, 3000, 1, 6);
    auto mixed_double = [](SplitMix64Uniform& rng) {
        const double u = rng.next();
        const double v = std::floor(rng.next() * 8.0);
        if (u < 0.3) return v * 0.7e-10 - 1e-10;
        if (u < 0.6) return v * 1e200;
        return 1e6 + v * 0.5e-10;  // distinct doubles closer than epsilon, far from zero
    };
    expect_matches_brute_force<double, 2>(mixed_double, 3000, 1, 7);
}

TEST(EpsilonPointIndex, LatestMatchWins) {
    EpsilonPointIndex<float, 3> index(kEpsilon);
    const float a = 0.0f, b = 0.9e-10f, c = 1.8e-10f;  // a-b and b-c within epsilon, a-c not
    EXPECT_EQ(index.add({a, 0, 0}, 0), 0);
    EXPECT_EQ(index.add({c, 0, 0}, 0), 1);
    EXPECT_EQ(index.find({b, 0, 0}, 0), 1) << "both match; upstream's chain gives the later";
    EXPECT_EQ(index.find({a, 0, 0}, 0), 0);
    EXPECT_EQ(index.add({b, 0, 0}, 0), 2);
    EXPECT_EQ(index.find({a, 0, 0}, 0), 2);
    EXPECT_EQ(index.find({b, 0, 0}, 1), -1) << "another group";
}

TEST(EpsilonPointIndex, EpsilonIsStrict) {
    EpsilonPointIndex<double, 2> index(kEpsilon);
    index.add({0.0, 0.0}, 0);
    EXPECT_EQ(index.find({kEpsilon, 0.0}, 0), -1) << "a difference of exactly epsilon does not match";
    EXPECT_EQ(index.find({std::nextafter(kEpsilon, 0.0), 0.0}, 0), 0);
    EXPECT_EQ(index.find({0.0, -std::nextafter(kEpsilon, 0.0)}, 0), 0);
}

TEST(EpsilonPointIndex, NanNeverMatchesInfinityDoes) {
    EpsilonPointIndex<float, 3> index(kEpsilon);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    index.add({nan, 0, 0}, 0);
    EXPECT_EQ(index.find({nan, 0, 0}, 0), -1);
    index.add({inf, 1, 2}, 0);
    EXPECT_EQ(index.find({inf, 1, 2}, 0), -1) << "inf - inf is NaN, as upstream computes it";
    index.add({3e38f, 1, 2}, 0);
    EXPECT_EQ(index.find({3e38f, 1, 2}, 0), 2);
}

// Many distinct points: every one is found again, and none finds another.
TEST(EpsilonPointIndex, ManyDistinctPoints) {
    EpsilonPointIndex<float, 3> index(kEpsilon);
    SplitMix64Uniform rng(8);
    std::vector<std::array<float, 3>> points;
    for (int k = 0; k < 200000; ++k) {
        std::array<float, 3> p{static_cast<float>(rng.next() * 20 - 10), 0.0f, static_cast<float>(rng.next() * 20 - 10)};
        if (index.find(p, 0) >= 0) continue;  // a repeat of a float pair: rare, allowed
        index.add(p, 0);
        points.push_back(p);
    }
    for (std::size_t k = 0; k < points.size(); ++k)
        ASSERT_EQ(index.find(points[k], 0), static_cast<int>(k)) << "point " << k;
    EXPECT_GT(points.size(), 199000u);
}

TEST(EpsilonPointIndex, RefusesBadEpsilon) {
    EXPECT_THROW((EpsilonPointIndex<float, 3>(0.0)), std::invalid_argument);
    EXPECT_THROW((EpsilonPointIndex<float, 3>(-1.0)), std::invalid_argument);
    EXPECT_THROW((EpsilonPointIndex<float, 3>(std::numeric_limits<double>::infinity())), std::invalid_argument);
}

}  // namespace
}  // namespace massscene
