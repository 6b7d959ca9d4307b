#include "massscene/density_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "massscene/testing/counting_uniform.h"
#include "massscene/testing/statistics.h"

namespace massscene {
namespace {

class Constant : public DensityField {
  public:
    explicit Constant(double d) : d_(d) {}
    double at(const Vec3&) const override { return d_; }

  private:
    double d_;
};

TEST(DensityFilter, KeepsWithProbabilityD) {
    testing::CountingUniform uniforms(11);
    const Constant field(0.3);
    const long n = 200000;
    long kept = 0;
    for (long i = 0; i < n; ++i) kept += keep_by_density(field, Vec3(), uniforms);
    EXPECT_EQ(uniforms.drawn(), n * kDensityUniformsPerCandidate);
    EXPECT_NEAR(kept, 0.3 * n, testing::binomial_tolerance(n, 0.3));
}

TEST(DensityFilter, ClampsAndDrawsOneUniformAlways) {
    testing::CountingUniform uniforms(12);
    const Constant one(1), above(7), zero(0), below(-2), nan(std::numeric_limits<double>::quiet_NaN());
    for (int i = 0; i < 1000; ++i) {
        EXPECT_TRUE(keep_by_density(one, Vec3(), uniforms));
        EXPECT_TRUE(keep_by_density(above, Vec3(), uniforms));
        EXPECT_FALSE(keep_by_density(zero, Vec3(), uniforms));
        EXPECT_FALSE(keep_by_density(below, Vec3(), uniforms));
        EXPECT_FALSE(keep_by_density(nan, Vec3(), uniforms));
    }
    EXPECT_EQ(uniforms.drawn(), 5000);
    EXPECT_EQ(clamp_density(0.25), 0.25);
}

// u = 1 (POV-Ray's rand can return it) keeps d = 1 and drops everything below.
class Ones : public UniformSource {
  public:
    double next() override { return 1.0; }
};

TEST(DensityFilter, UniformOfOne) {
    Ones ones;
    EXPECT_TRUE(keep_by_density(Constant(1), Vec3(), ones));
    EXPECT_FALSE(keep_by_density(Constant(0.999), Vec3(), ones));
}

}  // namespace
}  // namespace massscene
