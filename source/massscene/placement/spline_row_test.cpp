#include "massscene/placement/spline_row.h"

#include <gtest/gtest.h>

#include <cmath>

#include "massscene/placement/sampling.h"

namespace massscene {
namespace {

class Segment : public Curve {
  public:
    Vec3 at(double t) const override { return Vec3(1, 2, 3) + Vec3(4, 0, 3) * t; }  // length 5 on [0, 2]: 10
};

class Circle : public Curve {
  public:
    Vec3 at(double t) const override { return {std::cos(t), 0, std::sin(t)}; }
};

std::vector<Candidate> all(SplineRow& row) {
    std::vector<Candidate> out;
    Candidate c;
    while (row.next(c)) out.push_back(c);
    return out;
}

TEST(SplineRow, OpenRowHasBothEndsAtEqualSpacing) {
    const Segment segment;
    const ArcLength arc(segment, {0, 2});
    SplineRow row(arc, 5, false);
    const std::vector<Candidate> points = all(row);
    ASSERT_EQ(points.size(), 5u);
    for (int k = 0; k < 5; ++k) {
        EXPECT_NEAR(length(points[k].point - segment.at(0.5 * k)), 0, 1e-12) << "point " << k;
        EXPECT_NEAR(length(points[k].normal - Vec3(0.8, 0, 0.6)), 0, 1e-9) << "tangent " << k;
        EXPECT_EQ(points[k].part, nullptr);
    }
    EXPECT_EQ(points.back().point, segment.at(2)) << "the end exactly";
}

TEST(SplineRow, ClosedRingDoesNotRepeatTheEnd) {
    const Circle circle;
    const ArcLength arc(circle, {0, 2 * kPi});
    SplineRow ring(arc, 6, true);
    const std::vector<Candidate> chairs = all(ring);
    ASSERT_EQ(chairs.size(), 6u);
    for (int k = 0; k < 6; ++k) {
        const double a = 2 * kPi * k / 6;
        EXPECT_NEAR(length(chairs[k].point - Vec3(std::cos(a), 0, std::sin(a))), 0, 1e-8) << "chair " << k;
        EXPECT_NEAR(length(chairs[k].normal - Vec3(-std::sin(a), 0, std::cos(a))), 0, 1e-8)
            << "tangent of increasing parameter at chair " << k;
        const Candidate& next = chairs[(k + 1) % 6];
        EXPECT_NEAR(length(next.point - chairs[k].point), 1.0, 1e-8) << "chord of 60 degrees on the unit circle";
    }
}

TEST(SplineRow, OneAndZero) {
    const Segment segment;
    const ArcLength arc(segment, {0, 2});
    SplineRow one(arc, 1, false), none(arc, 0, false);
    const std::vector<Candidate> p = all(one);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].point, segment.at(0)) << "a row of one is its start";
    EXPECT_TRUE(all(none).empty());
    EXPECT_DOUBLE_EQ(row_position(10, 3, 4, false), 10);
    EXPECT_DOUBLE_EQ(row_position(10, 3, 4, true), 7.5);
}

}  // namespace
}  // namespace massscene
