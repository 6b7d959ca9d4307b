#include "massscene/placement/convex_hull.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "massscene/testing/statistics.h"
#include "massscene/testing/test_shapes.h"
#include "massscene/uniform_source.h"

namespace massscene {
namespace {

using testing::chi_square_test;

// A sheared, turned parallelepiped.
ConvexHull slanted() {
    ConvexHull hull;
    hull.corner = {-1, -0.5, 0.2};
    hull.edges[0] = {2.0, 0.3, 0.1};
    hull.edges[1] = {-0.2, 1.5, 0.4};
    hull.edges[2] = {0.3, -0.1, 1.8};
    return hull;
}

// Lines meeting the hull meet a ball inside it with chance S_ball / S_hull
// (Cauchy), wherever the ball is, and enter it uniformly over its sphere.
void check_lines_through(const LineHull& hull, const testing::Sphere& ball, std::uint64_t seed) {
    SplitMix64Uniform uniforms(seed);
    const int bands = 8, sectors = 8;
    std::vector<long> counts(bands * sectors, 0);
    const long lines = 400000;
    long met = 0;
    std::vector<Hit> hits;
    for (long i = 0; i < lines; ++i) {
        double u[5];
        for (double& v : u) v = uniforms.next();
        Vec3 p, dir;
        hull.line(u[0], u[1], u[2], u[3], u[4], p, dir);
        ASSERT_NEAR(length(dir), 1.0, 1e-12);
        ball.all_hits(p - dir * 10, dir, 20, hits);
        if (hits.empty()) continue;
        ++met;
        const Vec3 d = (hits.front().point - ball.centre()) * (1 / ball.radius());
        ++counts[testing::sphere_cell(d.x, d.y, d.z, bands, sectors)];
    }
    const double share = 4 * kPi * ball.radius() * ball.radius() / hull.surface_area();
    EXPECT_NEAR(met, lines * share, testing::binomial_tolerance(lines, share)) << "Cauchy's share";
    const auto result = chi_square_test(counts, std::vector<double>(counts.size(), 1.0 / counts.size()));
    EXPECT_TRUE(result.passed()) << "entry points on the ball: " << result.describe();
}

TEST(LineHull, LinesThroughAParallelepipedAreIsotropicAndUniform) {
    const LineHull hull(slanted());
    // Off centre, well inside: p = corner + 0.3 e0 + 0.6 e1 + 0.5 e2.
    const ConvexHull h = slanted();
    const Vec3 centre = h.corner + h.edges[0] * 0.3 + h.edges[1] * 0.6 + h.edges[2] * 0.5;
    ASSERT_TRUE(hull.contains(centre));
    check_lines_through(hull, testing::Sphere(centre, 0.3), 71);
}

TEST(LineHull, LinesThroughABoxAreIsotropicAndUniform) {
    const LineHull hull = LineHull::from_box({{0, 0, 0}, {4, 1, 0.5}});
    EXPECT_NEAR(hull.surface_area(), 2 * (4 + 2 + 0.5), 1e-12);
    check_lines_through(hull, testing::Sphere({3.2, 0.6, 0.25}, 0.2), 72);
}

TEST(LineHull, LinesThroughABallAreIsotropicAndUniform) {
    ConvexHull ball_hull;
    ball_hull.centre = {1, 2, 3};
    ball_hull.radius = 2;
    const LineHull hull(ball_hull);
    EXPECT_NEAR(hull.surface_area(), 16 * kPi, 1e-12);
    check_lines_through(hull, testing::Sphere({1.5, 1.2, 3.3}, 0.5), 73);
}

TEST(LineHull, ContainsAndGrows) {
    const LineHull hull(slanted());
    const ConvexHull h = slanted();
    EXPECT_TRUE(hull.contains(h.corner));
    EXPECT_TRUE(hull.contains(h.corner + (h.edges[0] + h.edges[1] + h.edges[2]) * (1 - 1e-9)));
    // Just outside the face across edge 0 at the corner, along its normal.
    Vec3 n = normalized(cross(h.edges[1], h.edges[2]));
    if (dot(n, h.edges[0]) > 0) n = -n;
    const Vec3 face_point = h.corner + h.edges[1] * 0.5 + h.edges[2] * 0.5;
    EXPECT_FALSE(hull.contains(face_point + n * 0.01));
    const LineHull bigger = hull.grown(0.02);
    EXPECT_TRUE(bigger.contains(face_point + n * 0.019));
    EXPECT_FALSE(bigger.contains(face_point + n * 0.021));
    const Sphere3 s = hull.bounding_sphere();
    EXPECT_LE(length(h.corner - s.centre), s.radius + 1e-12);
    ConvexHull flat = slanted();
    flat.edges[2] = flat.edges[0] * 2;
    EXPECT_THROW(LineHull{flat}, std::invalid_argument);
}

}  // namespace
}  // namespace massscene
