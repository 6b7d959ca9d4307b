#include "massscene/avoid_filter.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "massscene/uniform_source.h"

namespace massscene {
namespace {

class Ball : public Region {
  public:
    bool inside(const Vec3& p) const override { return dot(p, p) <= 1; }
};

TEST(AvoidFilter, NoAllowedPointWithinDistanceBruteForce) {
    SplitMix64Uniform rng(31);
    std::vector<Vec3> avoided(2000);
    for (Vec3& p : avoided) p = Vec3(rng.next() * 10, rng.next() * 10, rng.next() * 2);
    const double d = 0.3;
    AvoidFilter filter;
    filter.add_points(avoided, d);
    long allowed = 0;
    for (int q = 0; q < 20000; ++q) {
        const Vec3 p(rng.next() * 10, rng.next() * 10, rng.next() * 2);
        double nearest = 1e300;
        for (const Vec3& a : avoided) nearest = std::min(nearest, length(p - a));
        ASSERT_EQ(filter.allows(p), nearest >= d) << "query " << q << " nearest " << nearest;
        allowed += nearest >= d;
    }
    EXPECT_GT(allowed, 1000) << "the test must see both answers";
    EXPECT_LT(allowed, 19000);
}

TEST(AvoidFilter, DistanceExactlyDIsAllowed) {
    AvoidFilter filter;
    filter.add_points({Vec3(0, 0, 0)}, 0.5);
    EXPECT_TRUE(filter.allows(Vec3(0.5, 0, 0)));
    EXPECT_FALSE(filter.allows(Vec3(0.4999, 0, 0)));
}

TEST(AvoidFilter, SeveralSetsAndRegionsAllApply) {
    const Ball ball;
    AvoidFilter filter;
    EXPECT_TRUE(filter.empty());
    filter.add_points({Vec3(5, 0, 0)}, 1);
    filter.add_points({Vec3(-5, 0, 0)}, 2);
    filter.add_region(ball);
    EXPECT_FALSE(filter.empty());
    EXPECT_FALSE(filter.allows(Vec3(0.5, 0, 0))) << "inside the region";
    EXPECT_FALSE(filter.allows(Vec3(5.5, 0, 0)));
    EXPECT_FALSE(filter.allows(Vec3(-3.5, 0, 0))) << "the second set's own distance";
    EXPECT_TRUE(filter.allows(Vec3(3.5, 0, 0)));
    EXPECT_TRUE(filter.allows(Vec3(0, 2, 0)));
}

TEST(AvoidFilter, ZeroDistanceAvoidsNothingNegativeThrows) {
    AvoidFilter filter;
    filter.add_points({Vec3(0, 0, 0)}, 0);
    EXPECT_TRUE(filter.allows(Vec3(0, 0, 0)));
    EXPECT_THROW(filter.add_points({Vec3()}, -1), std::invalid_argument);
}

}  // namespace
}  // namespace massscene
