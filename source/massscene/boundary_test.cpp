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

// The inside test turned inside out: the solid is everything but a sphere.
class Complement : public Geometry {
  public:
    explicit Complement(const Geometry& g) : g_(g) {}
    Box bounds() const override { return g_.bounds(); }
    bool inside(const Vec3& p) const override { return !g_.inside(p); }
    bool first_hit(const Vec3& o, const Vec3& d, double t, Hit& out) const override { return g_.first_hit(o, d, t, out); }
    void all_hits(const Vec3& o, const Vec3& d, double t, std::vector<Hit>& out) const override {
        g_.all_hits(o, d, t, out);
    }
    Colour colour(const Vec3& p, const void* part) const override { return g_.colour(p, part); }

  private:
    const Geometry& g_;
};

TEST(Boundary, SolidOutsideBoundsOnlyForInverseObjects) {
    const Sphere ball({1, 2, 3}, 0.5);
    EXPECT_FALSE(solid_outside_bounds(ball, ball.bounds()));
    EXPECT_TRUE(solid_outside_bounds(Complement(ball), ball.bounds()));
}

TEST(Boundary, LineCrossingsAgreeWithProbesAlongTheNormal) {
    const SphereUnion body(Sphere({-0.5, 0, 0}, 1), Sphere({0.5, 0.2, 0}, 0.8));
    const Complement inverse(body);
    const double eps = boundary_epsilon(body.bounds());
    for (const Geometry* shape : {static_cast<const Geometry*>(&body), static_cast<const Geometry*>(&inverse)}) {
        const bool outside_state = solid_outside_bounds(*shape, shape->bounds());
        for (double y : {-0.9, -0.3, 0.0, 0.25, 0.7}) {
            const Vec3 dir = normalized(Vec3(1, 0.05, 0.1));
            const Vec3 origin = Vec3(-4, y, -0.2) - dir * 0.5;
            std::vector<Hit> hits;
            shape->all_hits(origin, dir, 10, hits);
            LineCrossings crossings(*shape, hits, dir, eps, outside_state);
            for (std::size_t i = 0; i < hits.size(); ++i) {
                const bool seam = is_hidden_seam(*shape, hits[i], eps);
                EXPECT_EQ(crossings.is_seam(i), seam) << "y " << y << " hit " << i << " of " << hits.size();
                if (seam) continue;
                const Vec3 n = crossings.outward_normal(i);
                EXPECT_NEAR(length(n - outward_normal(*shape, hits[i], dir, eps)), 0.0, 1e-12)
                    << "y " << y << " hit " << i;
            }
        }
    }
}

TEST(Boundary, LineCrossingsKeepSurfacesWithoutInside) {
    const Disc disc({0, 0, 0}, 1);
    std::vector<Hit> hits;
    const Vec3 dir(0, -1, 0);
    disc.all_hits({0.2, 1, 0.1}, dir, 2, hits);
    ASSERT_EQ(hits.size(), 1u);
    LineCrossings crossings(disc, hits, dir, 1e-6, false);
    EXPECT_FALSE(crossings.is_seam(0));
    EXPECT_LT(dot(crossings.outward_normal(0), dir), 0) << "faces the ray";
}

TEST(Boundary, FirstHitFromOutsideNeedsNoInsideTest) {
    const SphereUnion body(Sphere({-0.5, 0, 0}, 1), Sphere({0.5, 0, 0}, 1));
    const double eps = boundary_epsilon(body.bounds());
    Hit hit;
    Vec3 n;
    ASSERT_TRUE(first_boundary_hit_from_outside(body, {3, 0.1, 0}, {-1, 0, 0}, 10, eps, false, hit, n));
    EXPECT_NEAR(hit.point.x, 1.5 - 0.005, 1e-2);
    EXPECT_NEAR(length(n - normalized(hit.point - Vec3(0.5, 0, 0))), 0.0, 1e-12) << "out of the right sphere";
    const Complement inverse(body);
    ASSERT_TRUE(first_boundary_hit_from_outside(inverse, {3, 0.1, 0}, {-1, 0, 0}, 10, eps, true, hit, n));
    EXPECT_NEAR(length(n + normalized(hit.point - Vec3(0.5, 0, 0))), 0.0, 1e-12)
        << "the inverse's solid is outside the spheres: its normal points into them";
}

}  // namespace
}  // namespace massscene
