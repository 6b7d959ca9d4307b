#include "massscene/alternative_selector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "massscene/uniform_source.h"

namespace massscene {
namespace {

constexpr int kNothingRan = 0;
constexpr int kElseRan = -1;

// Drives the selector as the parser does and returns the branch that ran
// (1-based), kElseRan, or kNothingRan.
int choose(double value, const std::vector<double>& probabilities, bool has_else) {
    AlternativeSelector selector(value);
    int chosen = kNothingRan;
    for (std::size_t i = 0; i < probabilities.size(); ++i) {
        if (selector.on_case(probabilities[i]) == AlternativeSelector::CaseAction::Run) {
            EXPECT_EQ(chosen, kNothingRan) << "two branches ran for V = " << value;
            chosen = static_cast<int>(i) + 1;
        }
    }
    if (chosen != kNothingRan) {
        EXPECT_EQ(selector.on_else_or_end(), AlternativeSelector::EndAction::Done);
        EXPECT_FALSE(selector.else_runs());
        return chosen;
    }
    if (selector.on_else_or_end() == AlternativeSelector::EndAction::RunLastBranch) {
        EXPECT_TRUE(selector.branch_ran());
        EXPECT_FALSE(selector.else_runs()) << "the last branch and #else both ran for V = " << value;
        return selector.cases_seen();
    }
    return has_else && selector.else_runs() ? kElseRan : kNothingRan;
}

TEST(AlternativeSelector, BoundaryGoesToNextBranch) {
    const std::vector<double> p = {0.25, 0.25, 0.5};
    EXPECT_EQ(choose(0.0, p, false), 1) << "V = 0 belongs to the first branch";
    EXPECT_EQ(choose(0.25, p, false), 2) << "V = C_1 belongs to branch 2";
    EXPECT_EQ(choose(0.5, p, false), 3) << "V = C_2 belongs to branch 3";
    EXPECT_EQ(choose(0.4999999, p, false), 2);
}

TEST(AlternativeSelector, LastBranchTakesTotal) {
    EXPECT_EQ(choose(0.7, {0.3, 0.4}, false), 2) << "V = C_n belongs to the last branch";
    EXPECT_EQ(choose(0.7, {0.3, 0.4}, true), 2) << "even with an #else";
    EXPECT_EQ(choose(1.0, {0.6, 0.4}, false), 2) << "rand() = 1 with probabilities 0.6 + 0.4";
}

TEST(AlternativeSelector, TotalWithinToleranceCountsAsOne) {
    std::vector<double> tenths(10, 0.1);
    double sum = 0;
    for (double p : tenths) sum += p;
    ASSERT_NE(sum, 1.0) << "the test needs a floating sum that misses 1";
    EXPECT_EQ(choose(1.0, tenths, true), 10) << "sum = " << sum << " counts as 1, so V = 1 is the last branch";
    EXPECT_EQ(choose(0.95, tenths, true), 10);
    EXPECT_EQ(choose(0.05, tenths, true), 1);
}

TEST(AlternativeSelector, OutsideRunsElseOrNothing) {
    const std::vector<double> p = {0.2, 0.3};
    EXPECT_EQ(choose(-0.1, p, true), kElseRan) << "negative V runs #else";
    EXPECT_EQ(choose(-0.1, p, false), kNothingRan) << "and nothing without #else";
    EXPECT_EQ(choose(0.8, p, true), kElseRan) << "V beyond a total below 1 runs #else";
    EXPECT_EQ(choose(0.8, p, false), kNothingRan);
    EXPECT_EQ(choose(1.5, {0.5, 0.5}, true), kElseRan) << "V > 1 with total 1 runs #else";
    EXPECT_EQ(choose(std::nan(""), p, true), kElseRan) << "NaN lies outside every interval";
}

TEST(AlternativeSelector, ZeroProbabilityBranchNeverRuns) {
    const std::vector<double> p = {0.5, 0.0, 0.5};
    for (double v : {0.0, 0.25, 0.5, 0.75, 1.0}) EXPECT_NE(choose(v, p, false), 2) << "V = " << v;
    EXPECT_EQ(choose(0.5, p, false), 3) << "C_1 = C_2 = 0.5 goes past the empty branch";
}

TEST(AlternativeSelector, TrailingZeroBranchTakesExactlyTheTotal) {
    EXPECT_EQ(choose(1.0, {0.5, 0.5, 0.0}, true), 3) << "V = C_n goes to the last branch as written";
    EXPECT_EQ(choose(1.0, {0.5, 0.5, 0.0, 0.0}, false), 4);
    EXPECT_EQ(choose(0.5, {0.25, 0.25, 0.0}, false), 3) << "also for a total below 1";
    EXPECT_EQ(choose(0.75, {0.5, 0.5, 0.0}, true), 2) << "below C_n the zero branch takes nothing";
    EXPECT_EQ(choose(0.0, {0.0, 0.0}, true), 2) << "V = 0 = C_n: the last branch, not #else";
    EXPECT_EQ(choose(0.5, {0.0, 0.0}, true), kElseRan);
}

TEST(AlternativeSelector, NoCaseMeansDone) {
    AlternativeSelector selector(0.5);
    EXPECT_EQ(selector.on_else_or_end(), AlternativeSelector::EndAction::Done);
    EXPECT_EQ(selector.cases_seen(), 0);
    EXPECT_TRUE(selector.else_runs()) << "V = 0.5 lies outside [0, C_0] = [0, 0]";
}

TEST(AlternativeSelector, ReportsTotalAboveOne) {
    AlternativeSelector selector(0.1);
    selector.on_case(0.7);
    selector.on_case(0.7);
    EXPECT_TRUE(selector.total_exceeds_one());
    EXPECT_DOUBLE_EQ(selector.total(), 1.4);
    EXPECT_EQ(selector.cases_seen(), 2);
    AlternativeSelector exact(0.1);
    exact.on_case(0.6);
    exact.on_case(0.4 + 1e-12);
    EXPECT_FALSE(exact.total_exceeds_one()) << "within tolerance of 1 is not above 1";
}

TEST(AlternativeSelector, FrequenciesMatchProbabilities) {
    const std::vector<double> p = {0.86, 0.08, 0.06};  // the paper's letter soup
    const int draws = 100000;
    std::vector<int> counts(p.size() + 1, 0);
    SplitMix64Uniform rng(1234);
    for (int k = 0; k < draws; ++k) {
        const int branch = choose(rng.next(), p, false);
        ASSERT_GE(branch, 1) << "probabilities adding up to 1 must always pick a branch";
        ++counts[branch];
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double expected = draws * p[i];
        const double sigma = std::sqrt(draws * p[i] * (1 - p[i]));
        EXPECT_NEAR(counts[i + 1], expected, 4.5 * sigma) << "branch " << i + 1;
    }
}

}  // namespace
}  // namespace massscene
