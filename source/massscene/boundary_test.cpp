#include "massscene/boundary.h"

#include <gtest/gtest.h>

#include "massscene/testing/test_shapes.h"

namespace massscene {
namespace {

using testing::AxisBox;
using testing::Disc;
using testing::FlippedNormals;
using testing::Sphere;
using testing::SphereUnion;

TEST(Boundary, EpsilonScalesWithBoundsAndMagnitude) {
    EXPECT_NEAR(boundary_epsilon({{0, 0, 0}, {3, 4, 0}}), 5e-6, 1e-18);
    EXPECT_GT(boundary_epsilon({{1e9, 1e9, 1e9}, {1e9 + 1e-3, 1e9, 1e9}}), 1e9 * 1e-16 * 4)
        << "must stay resolvable next to large coordinates";
    EXPECT_GT(boundary_epsilon({{0, 0, 0}, {0, 0, 0}}), 0.0) << "a degenerate box still gets a positive epsilon";
}

TEST(Boundary, SeamOnlyInsideTheOtherMember) {
    const SphereUnion body(Sphere({-0.5, 0, 0}, 1), Sphere({0.5, 0, 0}, 1));
    const double eps = boundary_epsilon(body.bounds());
    std::vector<Hit> hits;
    body.all_hits({-3, 0, 0}, {1, 0, 0}, 6, hits);
    ASSERT_EQ(hits.size(), 4u);
    EXPECT_FALSE(is_hidden_seam(body, hits[0], eps)) << "entry into the union is surface";
    EXPECT_TRUE(is_hidden_seam(body, hits[1], eps)) << "the right sphere's entry lies inside the left one";
    EXPECT_TRUE(is_hidden_seam(body, hits[2], eps)) << "the left sphere's exit lies inside the right one";
    EXPECT_FALSE(is_hidden_seam(body, hits[3], eps)) << "exit from the union is surface";
}

TEST(Boundary, OpenSurfaceIsKept) {
    const Disc disc({0, 0, 0}, 1);
    Hit hit;
    ASSERT_TRUE(disc.first_hit({0.2, 1, 0}, {0, -1, 0}, 2, hit));
    EXPECT_FALSE(is_hidden_seam(disc, hit, 1e-6)) << "neither side is inside, so it is not a seam";
}

TEST(Boundary, OutwardNormalIgnoresRawSign) {
    const Sphere ball({1, 0, 0}, 2);
    const FlippedNormals flipped(ball);
    const double eps = boundary_epsilon(ball.bounds());
    for (const Geometry* shape : {static_cast<const Geometry*>(&ball), static_cast<const Geometry*>(&flipped)}) {
        std::vector<Hit> hits;
        const Vec3 dir(0, 0, 1);
        shape->all_hits({1.5, 0.3, -5}, dir, 10, hits);
        ASSERT_EQ(hits.size(), 2u);
        for (const Hit& h : hits) {
            const Vec3 n = outward_normal(*shape, h, dir, eps);
            EXPECT_NEAR(length(n), 1.0, 1e-12);
            EXPECT_GT(dot(n, h.point - Vec3(1, 0, 0)), 0) << "normal must point out of the sphere, at t = " << h.t;
        }
    }
}

TEST(Boundary, OutwardNormalOfOpenSurfaceFacesTheRay) {
    const Disc disc({0, 0, 0}, 1);
    const FlippedNormals flipped(disc);
    for (const Geometry* shape : {static_cast<const Geometry*>(&disc), static_cast<const Geometry*>(&flipped)}) {
        for (double from : {1.0, -1.0}) {
            Hit hit;
            const Vec3 dir(0, -from, 0);
            ASSERT_TRUE(shape->first_hit({0.1, from, 0.1}, dir, 2, hit));
            const Vec3 n = outward_normal(*shape, hit, dir, 1e-6);
            EXPECT_LT(dot(n, dir), 0) << "ray from y = " << from << " must see the normal facing it";
        }
    }
}

TEST(Boundary, FirstBoundaryHitSkipsSeams) {
    // From inside the left sphere, the first hit is the right sphere's seam.
    const SphereUnion body(Sphere({-0.5, 0, 0}, 1), Sphere({0.5, 0, 0}, 1));
    const double eps = boundary_epsilon(body.bounds());
    Hit hit;
    ASSERT_TRUE(first_boundary_hit(body, {-1, 0, 0}, {1, 0, 0}, 5, eps, hit));
    EXPECT_NEAR(hit.point.x, 1.5, 1e-12) << "the union's exit, past both seam crossings";
    EXPECT_FALSE(first_boundary_hit(body, {-1, 0, 0}, {1, 0, 0}, 1.2, eps, hit))
        << "only seams lie within t_max";
    ASSERT_TRUE(first_boundary_hit(body, {-3, 0, 0}, {1, 0, 0}, 5, eps, hit));
    EXPECT_NEAR(hit.point.x, -1.5, 1e-12);
}

}  // namespace
}  // namespace massscene
