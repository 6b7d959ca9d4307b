#include "massscene/placement/surface_uniform_sampler.h"

#include <gtest/gtest.h>

#include <cmath>

#include "massscene/testing/counting_uniform.h"
#include "massscene/testing/draw_surface_points.h"
#include "massscene/testing/statistics.h"
#include "massscene/testing/test_shapes.h"

namespace massscene {
namespace {

using testing::chi_square_test;
using testing::CountingUniform;
using testing::draw_surface_points;

TEST(SurfaceUniformSampler, ConstructionLeavesTheStreamAlone) {
    const testing::Sphere ball({0, 0, 0}, 1);
    CountingUniform uniforms(50);
    SurfaceUniformSampler sampler(ball, ball.bounds());
    EXPECT_EQ(uniforms.drawn(), 0) << "the pilot draws from its own source";
    EXPECT_EQ(sampler.crossing_bound(), 2) << "a line crosses a sphere at most twice";
    const long tries = draw_surface_points(sampler, uniforms, 100, [](const Candidate&) {});
    EXPECT_EQ(uniforms.drawn(), kSurfaceUniformUniformsPerTry * tries);
}

TEST(SurfaceUniformSampler, UniformOnASphere) {
    const testing::Sphere ball({3, -1, 2}, 2);
    CountingUniform uniforms(51);
    SurfaceUniformSampler sampler(ball, ball.bounds());
    const int bands = 10, sectors = 8;
    std::vector<long> counts(bands * sectors, 0);
    draw_surface_points(sampler, uniforms, 80000, [&](const Candidate& c) {
        const Vec3 d = (c.point - ball.centre()) * 0.5;
        ASSERT_NEAR(length(d), 1.0, 1e-9);
        ASSERT_NEAR(dot(c.normal, d), 1.0, 1e-9) << "normal must point out, entry or exit";
        ++counts[testing::sphere_cell(d.x, d.y, d.z, bands, sectors)];
    });
    const auto result = chi_square_test(counts, std::vector<double>(counts.size(), 1.0 / counts.size()));
    EXPECT_TRUE(result.passed()) << result.describe();
}

TEST(SurfaceUniformSampler, BoxFaceAreaShares) {
    const Box box{{-1, 0, 2}, {0, 2, 5}};  // 1 x 2 x 3
    const testing::AxisBox shape(box);
    CountingUniform uniforms(52);
    SurfaceUniformSampler sampler(shape, box);
    std::vector<long> counts(6, 0);  // -x, +x, -y, +y, -z, +z
    draw_surface_points(sampler, uniforms, 60000, [&](const Candidate& c) {
        const Vec3& n = c.normal;
        const int axis = std::fabs(n.x) > 0.5 ? 0 : std::fabs(n.y) > 0.5 ? 1 : 2;
        const double sign = axis == 0 ? n.x : axis == 1 ? n.y : n.z;
        ASSERT_NEAR(std::fabs(sign), 1.0, 1e-12) << "a face normal";
        ASSERT_GT(dot(n, c.point - box.centre()), 0) << "pointing out";
        ++counts[2 * axis + (sign > 0)];
    });
    const double x = 2 * 3, y = 1 * 3, z = 1 * 2, total = 2 * (x + y + z);
    const auto result = chi_square_test(counts, {x / total, x / total, y / total, y / total, z / total, z / total});
    EXPECT_TRUE(result.passed()) << result.describe();
}

TEST(SurfaceUniformSampler, CupInnerWallGetsItsShare) {
    const testing::OpenCup cup(0.8, 1.0, 2.0, 0.25);
    CountingUniform uniforms(53);
    SurfaceUniformSampler sampler(cup, cup.bounds());
    EXPECT_GE(sampler.crossing_bound(), 4) << "lines through both walls cross four times";
    std::vector<long> counts(testing::OpenCup::kPatches, 0);
    draw_surface_points(sampler, uniforms, 80000, [&](const Candidate& c) {
        const auto patch = cup.patch_of(c.point);
        const Vec3 radial = normalized(Vec3(c.point.x, 0, c.point.z));
        switch (patch) {
            case testing::OpenCup::Patch::OuterWall: EXPECT_NEAR(dot(c.normal, radial), 1.0, 1e-9); break;
            case testing::OpenCup::Patch::InnerWall:
                EXPECT_NEAR(dot(c.normal, radial), -1.0, 1e-9) << "the inner wall faces the axis";
                break;
            case testing::OpenCup::Patch::Bottom: EXPECT_NEAR(c.normal.y, -1.0, 1e-12); break;
            case testing::OpenCup::Patch::Rim:
            case testing::OpenCup::Patch::Floor: EXPECT_NEAR(c.normal.y, 1.0, 1e-12); break;
        }
        ++counts[static_cast<int>(patch)];
    });
    std::vector<double> shares;
    for (int i = 0; i < testing::OpenCup::kPatches; ++i)
        shares.push_back(cup.area(static_cast<testing::OpenCup::Patch>(i)) / cup.total_area());
    const auto result = chi_square_test(counts, shares);
    EXPECT_TRUE(result.passed()) << "outer, inner, rim, bottom, floor " << counts[0] << " " << counts[1] << " "
                                 << counts[2] << " " << counts[3] << " " << counts[4] << ": " << result.describe();
}

TEST(SurfaceUniformSampler, UnionHasNoHiddenSeam) {
    const testing::Sphere left({-0.4, 0, 0}, 1.0), right({0.7, 0.1, 0}, 0.8);
    const testing::SphereUnion body(left, right);
    CountingUniform uniforms(54);
    SurfaceUniformSampler sampler(body, body.bounds());
    long on_left = 0, found = 0;
    draw_surface_points(sampler, uniforms, 60000, [&](const Candidate& c) {
        ++found;
        const bool is_left = c.part == &body.a();
        const testing::Sphere& own = is_left ? body.a() : body.b();
        const testing::Sphere& other = is_left ? body.b() : body.a();
        ASSERT_NEAR(length(c.point - own.centre()), own.radius(), 1e-9);
        ASSERT_GE(length(c.point - other.centre()), other.radius() - 1e-9)
            << "a point inside the other member is on the hidden seam";
        on_left += is_left;
    });
    // Exposed area of each sphere: its area less the cap inside the other.
    const double d = length(right.centre() - left.centre());
    const double plane = (d * d + left.radius() * left.radius() - right.radius() * right.radius()) / (2 * d);
    const double left_area = 4 * kPi * left.radius() * left.radius() - 2 * kPi * left.radius() * (left.radius() - plane);
    const double right_area =
        4 * kPi * right.radius() * right.radius() - 2 * kPi * right.radius() * (right.radius() - (d - plane));
    const double left_share = left_area / (left_area + right_area);
    EXPECT_NEAR(on_left, found * left_share, testing::binomial_tolerance(found, left_share));
}

TEST(SurfaceUniformSampler, OpenDiscIsUniformAndFacesTheRay) {
    const testing::Disc disc({0.5, 1.0, -0.5}, 2.0);
    CountingUniform uniforms(55);
    SurfaceUniformSampler sampler(disc, disc.bounds());
    const int rings = 10;
    std::vector<long> counts(rings, 0);
    long from_above = 0, found = 0;
    draw_surface_points(sampler, uniforms, 40000, [&](const Candidate& c) {
        ++found;
        ASSERT_NEAR(c.point.y, 1.0, 1e-12);
        ASSERT_LT(dot(c.normal, c.ray_dir), 0) << "a surface without inside faces the ray";
        from_above += c.normal.y > 0;
        const double r2 = (std::pow(c.point.x - 0.5, 2) + std::pow(c.point.z + 0.5, 2)) / 4.0;
        ++counts[std::min(rings - 1, static_cast<int>(r2 * rings))];
    });
    const auto result = chi_square_test(counts, std::vector<double>(rings, 1.0 / rings));
    EXPECT_TRUE(result.passed()) << result.describe();
    EXPECT_NEAR(from_above, found * 0.5, testing::binomial_tolerance(found, 0.5)) << "lines come from both sides";
}

}  // namespace
}  // namespace massscene
