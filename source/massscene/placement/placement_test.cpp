#include "massscene/placement/placement.h"

#include <gtest/gtest.h>

#include <string>

namespace massscene {
namespace {

TEST(Placement, NamesReadAsTheDirective) {
    EXPECT_EQ(std::string(placement_name(Placement::Inside)), "inside");
    EXPECT_EQ(std::string(placement_name(Placement::OnTop)), "on_top");
    EXPECT_EQ(std::string(placement_name(Placement::SurfaceUniform)), "on_surface uniform");
    EXPECT_EQ(std::string(placement_name(Placement::SurfaceChord)), "on_surface chord");
    EXPECT_EQ(std::string(placement_name(Placement::SurfaceProbe)), "on_surface probe");
    EXPECT_EQ(std::string(placement_name(Placement::Along)), "along");
}

TEST(Placement, OnSurfaceHoldsForTheSurfaceMethodsOnly) {
    EXPECT_FALSE(on_surface(Placement::Inside));
    EXPECT_FALSE(on_surface(Placement::OnTop));
    EXPECT_TRUE(on_surface(Placement::SurfaceUniform));
    EXPECT_TRUE(on_surface(Placement::SurfaceChord));
    EXPECT_TRUE(on_surface(Placement::SurfaceProbe));
    EXPECT_FALSE(on_surface(Placement::Along));
}

}  // namespace
}  // namespace massscene
