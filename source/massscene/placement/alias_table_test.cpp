#include "massscene/placement/alias_table.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "massscene/testing/statistics.h"
#include "massscene/uniform_source.h"

namespace massscene {
namespace {

using testing::chi_square_test;

TEST(AliasTable, DrawsInProportionToTheWeights) {
    const std::vector<double> weights = {3, 0.5, 0, 7, 1e-3, 2, 2, 0.25};
    const AliasTable table(weights);
    double total = 0;
    for (double w : weights) total += w;
    EXPECT_DOUBLE_EQ(table.total(), total);
    SplitMix64Uniform uniforms(3);
    std::vector<long> counts(weights.size(), 0);
    for (int i = 0; i < 400000; ++i) ++counts[table.draw(uniforms.next())];
    std::vector<double> p;
    for (double w : weights) p.push_back(w / total);
    const auto result = chi_square_test(counts, p);
    EXPECT_TRUE(result.passed()) << result.describe();
    EXPECT_EQ(counts[2], 0) << "a weight of 0 is never drawn";
}

TEST(AliasTable, EveryUniformGivesAValidIndexAndTheMapIsExact) {
    // The map u -> index is piecewise constant; the measure of each index's
    // set of u, summed over a fine grid of u, is its weight's share.
    const std::vector<double> weights = {1, 0, 2, 5};
    const AliasTable table(weights);
    const int steps = 8000;  // a multiple of 4 columns: each column's cells are split exactly
    std::vector<int> hits(weights.size(), 0);
    for (int i = 0; i < steps; ++i) ++hits[table.draw((i + 0.5) / steps)];
    EXPECT_EQ(hits[0], 1000);
    EXPECT_EQ(hits[1], 0);
    EXPECT_EQ(hits[2], 2000);
    EXPECT_EQ(hits[3], 5000);
    EXPECT_LT(table.draw(0.0), weights.size());
    EXPECT_LT(table.draw(1.0), weights.size());
    EXPECT_NE(table.draw(1.0), 1u);
}

TEST(AliasTable, OneWeightAlwaysDrawsIt) {
    const AliasTable table({0.2});
    EXPECT_EQ(table.draw(0.0), 0u);
    EXPECT_EQ(table.draw(0.7), 0u);
    EXPECT_EQ(table.draw(1.0), 0u);
}

TEST(AliasTable, RefusesBadWeights) {
    EXPECT_THROW(AliasTable(std::vector<double>{}), std::invalid_argument);
    EXPECT_THROW(AliasTable({0, 0}), std::invalid_argument);
    EXPECT_THROW(AliasTable({1, -1}), std::invalid_argument);
    EXPECT_THROW(AliasTable({1, 1.0 / 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace massscene
