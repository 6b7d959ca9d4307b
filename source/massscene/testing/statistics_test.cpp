#include "massscene/testing/statistics.h"

#include <gtest/gtest.h>

namespace massscene::testing {
namespace {

TEST(Statistics, NormalQuantileMatchesTables) {
    EXPECT_NEAR(normal_upper_quantile(0.025), 1.959964, 1e-6);
    EXPECT_NEAR(normal_upper_quantile(1e-6), 4.753424, 1e-6);
    EXPECT_NEAR(normal_upper_quantile(0.5), 0.0, 1e-12);
}

TEST(Statistics, WilsonHilfertyMatchesTables) {
    // Tabulated upper quantiles of the chi-square distribution.
    EXPECT_NEAR(chi_square_upper_quantile(10, 0.001), 29.588, 0.01 * 29.588);
    EXPECT_NEAR(chi_square_upper_quantile(50, 0.001), 86.661, 0.01 * 86.661);
    EXPECT_NEAR(chi_square_upper_quantile(5, 0.05), 11.070, 0.01 * 11.070);
}

TEST(Statistics, ChiSquareTestCountsAndFlags) {
    const ChiSquareResult fair = chi_square_test({100, 100, 100, 100}, {0.25, 0.25, 0.25, 0.25});
    EXPECT_DOUBLE_EQ(fair.statistic, 0.0);
    EXPECT_EQ(fair.dof, 3);
    EXPECT_TRUE(fair.passed()) << fair.describe();
    const ChiSquareResult skewed = chi_square_test({1000, 0}, {0.5, 0.5});
    EXPECT_FALSE(skewed.passed()) << skewed.describe();
    const ChiSquareResult impossible = chi_square_test({10, 10, 1}, {0.5, 0.5, 0.0});
    EXPECT_TRUE(impossible.impossible_bin);
    EXPECT_FALSE(impossible.passed());
}

}  // namespace
}  // namespace massscene::testing
