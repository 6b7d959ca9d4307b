#include "massscene/spatial_hash.h"

#include <gtest/gtest.h>

#include <cmath>

#include "massscene/uniform_source.h"

namespace massscene {
namespace {

bool brute_force_within(const std::vector<Vec3>& points, const Vec3& p, double d) {
    for (const Vec3& q : points)
        if (dot(q - p, q - p) < d * d) return true;
    return false;
}

Vec3 random_point(SplitMix64Uniform& rng, const Vec3& origin, double side) {
    return origin + Vec3(rng.next(), rng.next(), rng.next()) * side;
}

// Inserts points that pass the check, as a layout does, and compares every
// query with brute force.
void expect_matches_brute_force(const Vec3& origin, double side, double d, std::uint64_t seed) {
    SplitMix64Uniform rng(seed);
    SpatialHash hash(d);
    std::vector<Vec3> points;
    for (int k = 0; k < 4000; ++k) {
        const Vec3 p = random_point(rng, origin, side);
        const bool expected = brute_force_within(points, p, d);
        ASSERT_EQ(hash.has_point_within(p), expected)
            << "query " << k << " at (" << p.x << ", " << p.y << ", " << p.z << ") with " << points.size()
            << " points, d = " << d;
        if (!expected) {
            hash.insert(p);
            points.push_back(p);
        }
    }
    EXPECT_EQ(hash.size(), points.size());
    EXPECT_GT(points.size(), 100u) << "the test should place a fair number of points";
}

TEST(SpatialHash, MatchesBruteForce) { expect_matches_brute_force({0, 0, 0}, 10.0, 0.7, 1); }

TEST(SpatialHash, NegativeCoordinates) { expect_matches_brute_force({-7.3, -20.0, -0.5}, 6.0, 0.45, 2); }

TEST(SpatialHash, HugeCoordinates) {
    expect_matches_brute_force({1e12, -3e12, 5e11}, 400.0, 30.0, 3);
    // Cells this small at this magnitude are below the coordinates' own resolution.
    expect_matches_brute_force({1e9, 2e9, -1e9}, 1e-4, 1e-5, 4);
}

TEST(SpatialHash, ExactDistanceIsAllowed) {
    SpatialHash hash(0.1);
    hash.insert({0.0, 0.0, 0.0});
    EXPECT_FALSE(hash.has_point_within({0.1, 0.0, 0.0})) << "distance == D is not too close";
    EXPECT_FALSE(hash.has_point_within({0.0, -0.1, 0.0}));
    EXPECT_TRUE(hash.has_point_within({std::nextafter(0.1, 0.0), 0.0, 0.0})) << "just below D is too close";
    EXPECT_TRUE(hash.has_point_within({0.0, 0.0, 0.0}));
    SpatialHash unit(1.0);
    unit.insert({0.0, 0.0, 0.0});
    EXPECT_FALSE(unit.has_point_within({0.6, 0.8, 0.0})) << "a 3-4-5 diagonal at exactly D";
    EXPECT_TRUE(unit.has_point_within({0.6, 0.79, 0.0}));
}

TEST(SpatialHash, ZeroDistanceNeverTooClose) {
    SpatialHash hash(0.0);
    hash.insert({1.0, 2.0, 3.0});
    hash.insert({1.0, 2.0, 3.0});
    EXPECT_FALSE(hash.has_point_within({1.0, 2.0, 3.0})) << "no distance is below 0";
    EXPECT_EQ(hash.size(), 2u);
}

TEST(SpatialHash, ManyPointsInOneRegionStayCorrectAfterGrowth) {
    // Inserting without checks: dense clusters and many rehashes.
    SplitMix64Uniform rng(8);
    SpatialHash hash(0.05);
    std::vector<Vec3> points;
    for (int k = 0; k < 20000; ++k) {
        points.push_back(random_point(rng, {0, 0, 0}, 1.0));
        hash.insert(points.back());
    }
    for (int k = 0; k < 2000; ++k) {
        const Vec3 p = random_point(rng, {-0.1, -0.1, -0.1}, 1.2);
        ASSERT_EQ(hash.has_point_within(p), brute_force_within(points, p, 0.05)) << "query " << k;
    }
}

TEST(SpatialHash, ReservingChangesNoAnswer) {
    // Reserved before, during (with points in it) and past what is then inserted.
    SplitMix64Uniform rng(9);
    SpatialHash hash(0.05);
    hash.reserve(500);
    std::vector<Vec3> points;
    for (int k = 0; k < 3000; ++k) {
        if (k == 1000) hash.reserve(20000);
        const Vec3 p = random_point(rng, {0, 0, 0}, 1.0);
        const bool expected = brute_force_within(points, p, 0.05);
        ASSERT_EQ(hash.has_point_within(p), expected) << "query " << k;
        if (!expected) {
            hash.insert(p);
            points.push_back(p);
        }
    }
    EXPECT_GT(points.size(), 500u) << "past the first reservation";
    SpatialHash none(0.0);
    none.reserve(1000);  // nothing is stored without a distance
    none.insert({0, 0, 0});
    EXPECT_FALSE(none.has_point_within({0, 0, 0}));
}

TEST(SpatialHash, TheLeastDistanceStillWorks) {
    // Its square is a normal double, and cells of its size hold points near 0 exactly.
    const double d = SpatialHash::kLeastDistance;
    SpatialHash hash(d);
    hash.insert({0.0, 0.0, 0.0});
    EXPECT_TRUE(hash.has_point_within({0.5 * d, 0.0, 0.0}));
    EXPECT_TRUE(hash.has_point_within({0.0, -0.7 * d, 0.0}));
    EXPECT_FALSE(hash.has_point_within({1.5 * d, 0.0, 0.0}));
    EXPECT_FALSE(hash.has_point_within({1.0, 1.0, 1.0}));
    EXPECT_THROW(SpatialHash(0.5 * d), std::invalid_argument);
    EXPECT_THROW(SpatialHash(1e-310), std::invalid_argument) << "a denormal would have made cells of infinite count";
}

TEST(SpatialHash, RejectsInvalidDistance) {
    EXPECT_THROW(SpatialHash(-1.0), std::invalid_argument);
    EXPECT_THROW(SpatialHash(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace massscene
