#include "massscene/deferred_points.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace massscene {
namespace {

TEST(DeferredPoints, KeepsPointNormalAndColourInIndexOrder) {
    DeferredPoints store;
    EXPECT_TRUE(store.empty());
    for (int i = 0; i < 100; ++i)
        store.add(Vec3(i, 2 * i, 3 * i), Vec3(0, 1, 0), Colour{i / 100.0, 0.5, 0.25, 0.1, 0.2});
    ASSERT_EQ(store.size(), 100u);
    for (std::size_t i = 0; i < store.size(); ++i) {
        const DeferredPoint& e = store.at(i);
        EXPECT_EQ(e.point, Vec3(i, 2.0 * i, 3.0 * i)) << "point " << i;
        EXPECT_EQ(e.normal, Vec3(0, 1, 0)) << "point " << i;
        EXPECT_EQ(e.colour.r, i / 100.0) << "point " << i;
        EXPECT_EQ(e.colour.f, 0.1);
        EXPECT_EQ(e.colour.t, 0.2);
    }
    const std::vector<Vec3> points = store.points();
    ASSERT_EQ(points.size(), 100u);
    EXPECT_EQ(points[42], Vec3(42, 84, 126));
}

TEST(DeferredPoints, EmptyAndOutOfRange) {
    DeferredPoints store;
    EXPECT_TRUE(store.points().empty());
    EXPECT_THROW(store.at(0), std::out_of_range);
    store.add({1, 2, 3}, {0, 0, 1}, {});
    EXPECT_THROW(store.at(1), std::out_of_range);
}

}  // namespace
}  // namespace massscene
