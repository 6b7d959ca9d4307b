#include "massscene/rate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "massscene/testing/statistics.h"

namespace massscene {
namespace {

// The number of tries is Poisson(R Q): mean and variance R Q.
TEST(RateClock, TriesArePoissonWithMeanRateTimesMeasure) {
    SplitMix64Uniform uniforms(41);
    const double rate = 3.5, measure = 20;  // mean 70
    const int runs = 4000;
    double sum = 0, sum2 = 0;
    for (int r = 0; r < runs; ++r) {
        RateClock clock(rate);
        long tries = 0;
        while (clock.next_try(measure, uniforms)) ++tries;
        sum += tries;
        sum2 += static_cast<double>(tries) * tries;
    }
    const double mu = rate * measure, mean = sum / runs, var = sum2 / runs - mean * mean;
    const double z = testing::normal_upper_quantile(testing::kSignificance / 2);
    EXPECT_NEAR(mean, mu, z * std::sqrt(mu / runs));
    // The sample variance of a Poisson(mu) count has standard error about sqrt((mu + 2 mu^2) / runs).
    EXPECT_NEAR(var, mu, z * std::sqrt((mu + 2 * mu * mu) / runs)) << "Poisson: variance equals the mean";
}

// A measure that changes half-way on the clock changes the rest of the run only.
TEST(RateClock, MeasureMayChangeDuringTheRun) {
    SplitMix64Uniform uniforms(42);
    const int runs = 4000;
    double sum = 0;
    for (int r = 0; r < runs; ++r) {
        RateClock clock(10);
        long tries = 0;
        while (clock.next_try(clock.elapsed() < 0.5 ? 2.0 : 6.0, uniforms)) ++tries;
        sum += tries;
    }
    // Tries: Poisson(20 x 0.5) before 0.5, the one crossing it at tau = 0.5 + Exp(20),
    // then Poisson(60 (1 - tau)): mean 10 + 1 + 60 (0.5 - 1/20) = 38, variance
    // 10 + 27 + 60^2 Var(tau) = 46 (up to terms of e^-10).
    const double z = testing::normal_upper_quantile(testing::kSignificance / 2);
    EXPECT_NEAR(sum / runs, 38.0, z * std::sqrt(46.0 / runs));
}

TEST(RateClock, RejectsNonPositiveRate) {
    EXPECT_THROW(RateClock(0), std::invalid_argument);
    EXPECT_THROW(RateClock(-1), std::invalid_argument);
    EXPECT_THROW(RateClock{HUGE_VAL}, std::invalid_argument);
}

}  // namespace
}  // namespace massscene
