#include "massscene/testing/test_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "massscene/uniform_source.h"

namespace massscene::testing {
namespace {

// Between consecutive hits of a line the inside test must alternate, and
// before the first and after the last it must be false: hits and inside()
// describe the same solid.
void expect_hits_agree_with_inside(const Geometry& shape, const std::string& name) {
    SplitMix64Uniform rng(77);
    const Box b = shape.bounds();
    const Vec3 c = b.centre();
    const double r = length(b.diagonal());
    std::vector<Hit> hits;
    int lines_with_hits = 0;
    for (int k = 0; k < 2000; ++k) {
        const Vec3 target = b.min + Vec3(rng.next() * b.diagonal().x, rng.next() * b.diagonal().y,
                                         rng.next() * b.diagonal().z);
        const double z = 1 - 2 * rng.next(), phi = 2 * 3.14159265358979 * rng.next();
        const Vec3 dir(std::sqrt(1 - z * z) * std::cos(phi), z, std::sqrt(1 - z * z) * std::sin(phi));
        const Vec3 origin = c + (target - c) - dir * r;
        shape.all_hits(origin, dir, 2 * r, hits);
        if (hits.empty()) continue;
        ++lines_with_hits;
        EXPECT_FALSE(shape.inside(origin + dir * (0.5 * hits.front().t))) << name << ": line " << k;
        bool expect_inside = true;
        for (std::size_t i = 0; i + 1 < hits.size(); ++i) {
            ASSERT_LE(hits[i].t, hits[i + 1].t) << name << ": hits must be sorted";
            const Vec3 mid = origin + dir * (0.5 * (hits[i].t + hits[i + 1].t));
            EXPECT_EQ(shape.inside(mid), expect_inside) << name << ": line " << k << " between hits " << i;
            expect_inside = !expect_inside;
        }
        EXPECT_FALSE(shape.inside(origin + dir * (hits.back().t + 1e-6 * r))) << name << ": line " << k;
        EXPECT_NEAR(length(hits.front().normal), 1.0, 1e-12) << name;
    }
    EXPECT_GT(lines_with_hits, 500) << name;
}

TEST(TestShapes, HitsAgreeWithInside) {
    expect_hits_agree_with_inside(Sphere({1, 2, 3}, 1.5), "sphere");
    expect_hits_agree_with_inside(AxisBox({{-1, 0, 2}, {1, 3, 2.5}}), "box");
    expect_hits_agree_with_inside(OpenCup(0.8, 1.0, 2.0, 0.3), "cup");
}

TEST(TestShapes, UnionReportsSeamHits) {
    const SphereUnion u(Sphere({-0.5, 0, 0}, 1), Sphere({0.5, 0, 0}, 1));
    std::vector<Hit> hits;
    u.all_hits({-3, 0, 0}, {1, 0, 0}, 6, hits);
    ASSERT_EQ(hits.size(), 4u) << "two members, two crossings each";
    EXPECT_NEAR(hits[1].point.x, -0.5, 1e-12) << "the second member's entry lies inside the first";
}

TEST(TestShapes, CupAreasAndPatches) {
    const OpenCup cup(1.0, 2.0, 3.0, 0.5);
    const double pi = 3.14159265358979323846;
    EXPECT_NEAR(cup.total_area(), 2 * pi * 2 * 3 + 2 * pi * 1 * 2.5 + pi * 3 + pi * 4 + pi * 1, 1e-12);
    EXPECT_EQ(cup.patch_of({0.5, 0.5, 0}), OpenCup::Patch::Floor);
    EXPECT_EQ(cup.patch_of({0, 2.0, 1.0}), OpenCup::Patch::InnerWall);
    EXPECT_EQ(cup.patch_of({2.0, 1.0, 0}), OpenCup::Patch::OuterWall);
    EXPECT_EQ(cup.patch_of({1.5, 3.0, 0}), OpenCup::Patch::Rim);
    EXPECT_EQ(cup.patch_of({0.2, 0.0, 0.2}), OpenCup::Patch::Bottom);
}

TEST(TestShapes, DiscHasNoInside) {
    const Disc disc({1, 2, 3}, 0.5);
    Hit hit;
    ASSERT_TRUE(disc.first_hit({1.1, 5, 3}, {0, -1, 0}, 10, hit));
    EXPECT_NEAR(hit.point.y, 2.0, 1e-15);
    EXPECT_NEAR(hit.point.x, 1.1, 1e-15);
    EXPECT_FALSE(disc.first_hit({1.6, 5, 3}, {0, -1, 0}, 10, hit)) << "outside the radius";
    EXPECT_FALSE(disc.inside({1, 2, 3}));
}

}  // namespace
}  // namespace massscene::testing
