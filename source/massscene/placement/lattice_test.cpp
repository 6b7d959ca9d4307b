#include "massscene/placement/lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "massscene/testing/counting_uniform.h"
#include "massscene/testing/statistics.h"

namespace massscene {
namespace {

using testing::CountingUniform;

TEST(Lattice, CoversTheBoxFromHalfASpacingIn) {
    const Box box{{-1, 0, 2}, {1.05, 0.5, 2.3}};
    const Lattice lattice(box, Vec3(0.5, 0.25, 0.1), 0, Lattice::Kind::Volume);
    EXPECT_EQ(lattice.points_x(), 5) << "2.05 / 0.5 = 4.1: five cells cover x";
    EXPECT_EQ(lattice.points_y(), 2) << "0.5 / 0.25 is two cells exactly, not three";
    EXPECT_EQ(lattice.points_z(), 3) << "0.3 / 0.1 = 2.9999999999999996 is three cells";
    const Vec3 first = lattice.point(0, 0, 0);
    EXPECT_DOUBLE_EQ(first.x, -0.75);
    EXPECT_DOUBLE_EQ(first.y, 0.125);
    EXPECT_DOUBLE_EQ(first.z, 2.05);
    EXPECT_EQ(Lattice(Box{{0, 0, 0}, {3, 1, 1}}, Vec3(0.1, 1, 1), 0, Lattice::Kind::Volume).points_x(), 30)
        << "3 / 0.1 = 30.000000000000004 adds no cell";
    EXPECT_EQ(Lattice(Box{{0, 0, 0}, {0, 0, 0}}, Vec3(1, 1, 1), 0, Lattice::Kind::Volume).size(), 1)
        << "a flat box still has its one cell";
}

TEST(Lattice, OrderIsXThenZThenY) {
    const Box box{{0, 0, 0}, {3, 2, 2}};
    Lattice lattice(box, Vec3(1, 1, 1), 0, Lattice::Kind::Volume);
    CountingUniform uniforms(1);
    std::vector<Vec3> points;
    Vec3 p;
    while (lattice.next(uniforms, p)) points.push_back(p);
    ASSERT_EQ(points.size(), 12u);
    std::size_t n = 0;
    for (int j = 0; j < 2; ++j)
        for (int k = 0; k < 2; ++k)
            for (int i = 0; i < 3; ++i) EXPECT_EQ(points[n++], Vec3(i + 0.5, j + 0.5, k + 0.5)) << "point " << n - 1;
    EXPECT_EQ(uniforms.drawn(), 0) << "no jitter, no uniforms";
    EXPECT_FALSE(lattice.next(uniforms, p));
}

TEST(Lattice, FaceLatticeHasXAndZOnTop) {
    const Box box{{0, -5, 0}, {2, 1, 1}};
    Lattice lattice(box, Vec3(1, 0, 0.5), 0, Lattice::Kind::Face);  // y spacing unused
    CountingUniform uniforms(2);
    std::vector<Vec3> points;
    Vec3 p;
    while (lattice.next(uniforms, p)) points.push_back(p);
    ASSERT_EQ(points.size(), 4u);
    EXPECT_EQ(points[0], Vec3(0.5, 1, 0.25));
    EXPECT_EQ(points[1], Vec3(1.5, 1, 0.25));
    EXPECT_EQ(points[2], Vec3(0.5, 1, 0.75));
    EXPECT_EQ(points[3], Vec3(1.5, 1, 0.75));
}

TEST(Lattice, JitterOneIsOnePointUniformInEachCell) {
    const Box box{{0, 0, 0}, {4, 3, 2}};
    const Vec3 s(1, 1, 1);
    CountingUniform uniforms(3);
    const int sub = 3;  // each cell cut into sub^3 equal parts
    std::vector<long> counts(sub * sub * sub, 0);
    const int reps = 1500;
    for (int rep = 0; rep < reps; ++rep) {
        Lattice lattice(box, s, 1, Lattice::Kind::Volume);
        std::vector<int> per_cell(24, 0);
        Vec3 p;
        while (lattice.next(uniforms, p)) {
            const int i = static_cast<int>(std::floor(p.x)), j = static_cast<int>(std::floor(p.y)),
                      k = static_cast<int>(std::floor(p.z));
            ASSERT_TRUE(i >= 0 && i < 4 && j >= 0 && j < 3 && k >= 0 && k < 2) << "inside the box's cells";
            ++per_cell[(j * 2 + k) * 4 + i];
            const int a = std::min(sub - 1, static_cast<int>((p.x - i) * sub));
            const int b = std::min(sub - 1, static_cast<int>((p.y - j) * sub));
            const int c = std::min(sub - 1, static_cast<int>((p.z - k) * sub));
            ++counts[(a * sub + b) * sub + c];
        }
        for (int n : per_cell) ASSERT_EQ(n, 1) << "one point per cell";
    }
    EXPECT_EQ(uniforms.drawn(), 3L * 24 * reps);
    const auto result = testing::chi_square_test(counts, std::vector<double>(counts.size(), 1.0 / counts.size()));
    EXPECT_TRUE(result.passed()) << "position within its cell: " << result.describe();
}

TEST(Lattice, JitterHalfStaysInTheMiddleHalf) {
    const Box box{{0, 0, 0}, {2, 2, 2}};
    Lattice lattice(box, Vec3(1, 1, 1), 0.5, Lattice::Kind::Face);
    CountingUniform uniforms(4);
    Vec3 p;
    long n = 0;
    while (lattice.next(uniforms, p)) {
        ++n;
        const double fx = p.x - std::floor(p.x), fz = p.z - std::floor(p.z);
        EXPECT_TRUE(fx >= 0.25 && fx <= 0.75 && fz >= 0.25 && fz <= 0.75) << p.x << " " << p.z;
        EXPECT_EQ(p.y, 2);
    }
    EXPECT_EQ(n, 4);
    EXPECT_EQ(uniforms.drawn(), 2 * 4) << "two uniforms per face point";
}

TEST(Lattice, RejectsBadArguments) {
    const Box box{{0, 0, 0}, {1, 1, 1}};
    EXPECT_THROW(Lattice(box, Vec3(0, 1, 1), 0, Lattice::Kind::Volume), std::invalid_argument);
    EXPECT_THROW(Lattice(box, Vec3(1, -1, 1), 0, Lattice::Kind::Volume), std::invalid_argument);
    EXPECT_NO_THROW(Lattice(box, Vec3(1, 0, 1), 0, Lattice::Kind::Face)) << "a face has no y spacing";
    EXPECT_THROW(Lattice(box, Vec3(1, 1, 1), 1.5, Lattice::Kind::Volume), std::invalid_argument);
    EXPECT_THROW(Lattice(box, Vec3(1, 1, 1), -0.1, Lattice::Kind::Volume), std::invalid_argument);
    EXPECT_THROW(Lattice(box, Vec3(1e-7, 1e-7, 1e-7), 0, Lattice::Kind::Volume), std::invalid_argument)
        << "1e21 points";
}

}  // namespace
}  // namespace massscene
