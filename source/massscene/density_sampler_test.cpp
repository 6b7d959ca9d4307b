#include "massscene/density_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "massscene/uniform_source.h"

namespace massscene {
namespace {

// Reference Implementation: the density interpolated and integrated by
// Simpson's rule (exact on linear pieces), inverted by bisection.
class ReferenceDensity {
  public:
    explicit ReferenceDensity(std::vector<double> y) : y_(std::move(y)) {
        total_ = integral_to(1.0);
    }

    double density(double t) const {
        const double s = t * (y_.size() - 1);
        const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(s), y_.size() - 2);
        return y_[i] + (y_[i + 1] - y_[i]) * (s - i);
    }

    double normalised_density(double t) const { return density(t) / total_; }
    double cdf(double t) const { return integral_to(t) / total_; }

    double inverse_cdf(double u) const {
        double lo = 0, hi = 1;
        while (true) {
            const double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi) return hi;
            (cdf(mid) >= u ? hi : lo) = mid;
        }
    }

  private:
    double simpson(double a, double b) const {
        return (b - a) / 6 * (density(a) + 4 * density(0.5 * (a + b)) + density(b));
    }
    double integral_to(double t) const {
        const double h = 1.0 / (y_.size() - 1);
        double sum = 0;
        std::size_t i = 0;
        for (; (i + 1) * h <= t && i + 1 < y_.size(); ++i) sum += simpson(i * h, (i + 1) * h);
        if (i * h < t) sum += simpson(i * h, t);
        return sum;
    }

    std::vector<double> y_;
    double total_;
};

std::vector<double> random_ordinates(SplitMix64Uniform& rng, std::size_t n, double zero_share) {
    std::vector<double> y(n);
    for (double& v : y) v = rng.next() < zero_share ? 0.0 : rng.next() * 10;
    y[n / 2] = 1;  // never all zero
    return y;
}

// Validation

TEST(DensityValidation, ReportsEachError) {
    const double one[] = {1.0};
    const double negative[] = {1.0, -0.5, 1.0};
    const double infinite[] = {1.0, std::numeric_limits<double>::infinity()};
    const double nan[] = {std::nan(""), 1.0};
    const double zeros[] = {0.0, 0.0, 0.0};
    const double fine[] = {0.0, 2.0};
    EXPECT_EQ(validate_ordinates(one, 1), DensityError::TooFewOrdinates);
    EXPECT_EQ(validate_ordinates(nullptr, 0), DensityError::TooFewOrdinates);
    EXPECT_EQ(validate_ordinates(negative, 3), DensityError::NegativeOrdinate);
    EXPECT_EQ(validate_ordinates(infinite, 2), DensityError::NonFiniteOrdinate);
    EXPECT_EQ(validate_ordinates(nan, 2), DensityError::NonFiniteOrdinate);
    EXPECT_EQ(validate_ordinates(zeros, 3), DensityError::AllZero);
    EXPECT_EQ(validate_ordinates(fine, 2), DensityError::None);
    EXPECT_STREQ(describe(DensityError::TooFewOrdinates), "fewer than 2 ordinates");
}

TEST(DensityValidation, ConstructorThrowsWithTheError) {
    try {
        PiecewiseLinearDensity density({0.0, 0.0});
        FAIL() << "all-zero ordinates were accepted";
    } catch (const DensityErrorException& e) {
        EXPECT_EQ(e.error(), DensityError::AllZero) << e.what();
    }
    EXPECT_THROW(PiecewiseLinearDensity({1.0, -1.0}), DensityErrorException);
}

// Small Arrays

TEST(PiecewiseLinearDensity, ConstantIsIdentity) {
    PiecewiseLinearDensity density({1.0, 1.0});
    for (double u : {0.0, 0.1, 0.25, 0.5, 0.9, 1.0})
        EXPECT_DOUBLE_EQ(density.inverse_cdf(u), u) << "constant density must map u to itself";
}

TEST(PiecewiseLinearDensity, RampIsSquareRoot) {
    PiecewiseLinearDensity density({0.0, 1.0});
    SplitMix64Uniform rng(7);
    for (int k = 0; k < 1000; ++k) {
        const double u = rng.next();
        EXPECT_NEAR(density.inverse_cdf(u), std::sqrt(u), 1e-15) << "u = " << u;
    }
    PiecewiseLinearDensity falling({1.0, 0.0});
    EXPECT_NEAR(falling.inverse_cdf(0.75), 1 - std::sqrt(0.25), 1e-15);
}

TEST(PiecewiseLinearDensity, NearlyFlatSegmentHasNoCancellation) {
    // The textbook root (-a + sqrt(a^2 + 2 (b - a) m)) / (b - a) loses all
    // digits here; the inverse must stay accurate to rounding level.
    const double slope = 1e-13;
    PiecewiseLinearDensity density({1.0, 1.0 + slope});
    for (double u : {1e-12, 0.3, 0.7, 1 - 1e-12}) {
        const double t = density.inverse_cdf(u);
        // F(t) = (t + slope t^2 / 2) / (1 + slope / 2), inverted to first order in slope.
        const double expected = u + 0.5 * slope * u * (1 - u);
        EXPECT_NEAR(t, expected, 4e-16) << "u = " << u;
        EXPECT_NEAR(density.cdf(t), u, 1e-15) << "u = " << u;
    }
}

TEST(PiecewiseLinearDensity, EndsOfSupport) {
    // Mass only on the middle segments [0.25, 0.75].
    PiecewiseLinearDensity density({0.0, 0.0, 1.0, 0.0, 0.0});
    EXPECT_DOUBLE_EQ(density.inverse_cdf(0.0), 0.25) << "u = 0 gives the left end of the support";
    EXPECT_DOUBLE_EQ(density.inverse_cdf(1.0), 0.75) << "u = 1 gives the right end of the support";
    EXPECT_DOUBLE_EQ(density.inverse_cdf(-3.0), 0.25) << "u is clamped";
    EXPECT_DOUBLE_EQ(density.inverse_cdf(7.0), 0.75) << "u is clamped";
    const double almost_one = 1 - 1e-16;
    EXPECT_LE(density.inverse_cdf(almost_one), 0.75);
    EXPECT_GT(density.inverse_cdf(almost_one), 0.75 - 1e-7);
    EXPECT_DOUBLE_EQ(density.inverse_cdf(0.5), 0.5);

    PiecewiseLinearDensity ramp({0.0, 1.0});
    EXPECT_EQ(ramp.inverse_cdf(0.0), 0.0);
    EXPECT_EQ(ramp.inverse_cdf(1.0), 1.0);
    EXPECT_LE(ramp.inverse_cdf(almost_one), 1.0);
    EXPECT_GE(ramp.inverse_cdf(almost_one), 1 - 1e-15);
}

TEST(PiecewiseLinearDensity, ZeroSegmentsGetNoValues) {
    const std::vector<double> y = {1.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 3.0, 1.0};
    PiecewiseLinearDensity density(y);
    SplitMix64Uniform rng(11);
    for (int k = 0; k < 100000; ++k) {
        const double t = density.inverse_cdf(rng.next());
        const double s = t * (y.size() - 1);
        const double segment = std::floor(s);
        const bool interior = s > segment;
        const bool in_zero_segment =
            interior && y[static_cast<std::size_t>(segment)] == 0 && y[static_cast<std::size_t>(segment) + 1] == 0;
        ASSERT_FALSE(in_zero_segment) << "t = " << t << " lies inside a zero-density segment";
    }
}

TEST(PiecewiseLinearDensity, SampleMapsToCentreAndDispersion) {
    PiecewiseLinearDensity gaussian({0.0, 0.1, 0.5, 0.9, 1.0, 0.9, 0.5, 0.1, 0.0});
    EXPECT_DOUBLE_EQ(gaussian.sample(0.5, 170.0, 30.0), 170.0) << "symmetric density: median at centre";
    EXPECT_DOUBLE_EQ(gaussian.sample(0.0, 170.0, 30.0), 140.0);
    EXPECT_DOUBLE_EQ(gaussian.sample(1.0, 170.0, 30.0), 200.0);
    EXPECT_EQ(gaussian.sample(0.123, 170.0, 0.0), 170.0) << "zero dispersion returns the centre";
    const double t = gaussian.inverse_cdf(0.3);
    EXPECT_DOUBLE_EQ(gaussian.sample(0.3, 170.0, 30.0), 140.0 + 60.0 * t);
}

// Exactness Against the Reference

TEST(PiecewiseLinearDensity, MatchesReferenceOnRandomArrays) {
    SplitMix64Uniform rng(2024);
    for (int array = 0; array < 20; ++array) {
        const std::size_t n = 2 + static_cast<std::size_t>(rng.next() * 40);
        const std::vector<double> y = random_ordinates(rng, n, 0.2);
        PiecewiseLinearDensity density(y);
        ReferenceDensity reference(y);
        for (int k = 0; k < 200; ++k) {
            const double u = rng.next();
            const double t = density.inverse_cdf(u);
            EXPECT_NEAR(reference.cdf(t), u, 1e-12) << "array " << array << " n = " << n << " u = " << u;
            EXPECT_NEAR(t, reference.inverse_cdf(u), 1e-6) << "array " << array << " n = " << n << " u = " << u;
            EXPECT_NEAR(density.pdf(t), reference.normalised_density(t), 1e-9 * (1 + density.pdf(t)))
                << "array " << array << " t = " << t;
        }
    }
}

TEST(PiecewiseLinearDensity, PdfIsNormalisedAndMatchesCdfSlope) {
    SplitMix64Uniform rng(5);
    const std::vector<double> y = random_ordinates(rng, 13, 0.0);
    PiecewiseLinearDensity density(y);
    double integral = 0;
    const int steps = 12 * 1000;  // midpoint rule, exact on each linear piece
    for (int k = 0; k < steps; ++k) integral += density.pdf((k + 0.5) / steps) / steps;
    EXPECT_NEAR(integral, 1.0, 1e-12);
    for (double t : {0.1, 0.37, 0.81}) {
        const double h = 1e-7;
        EXPECT_NEAR((density.cdf(t + h) - density.cdf(t - h)) / (2 * h), density.pdf(t), 1e-6) << "t = " << t;
    }
}

TEST(PiecewiseLinearDensity, RoundTrip) {
    SplitMix64Uniform rng(99);
    const std::vector<double> y = random_ordinates(rng, 50, 0.3);
    PiecewiseLinearDensity density(y);
    for (int k = 0; k < 10000; ++k) {
        const double u = rng.next();
        EXPECT_NEAR(density.cdf(density.inverse_cdf(u)), u, 1e-14) << "u = " << u;
    }
}

// Large Arrays

TEST(PiecewiseLinearDensity, LargeArrayMatchesReference) {
    SplitMix64Uniform rng(3);
    const std::vector<double> y = random_ordinates(rng, 100000, 0.1);
    PiecewiseLinearDensity density(y);
    ReferenceDensity reference(y);
    for (int k = 0; k < 20; ++k) {
        const double u = rng.next();
        EXPECT_NEAR(reference.cdf(density.inverse_cdf(u)), u, 1e-11) << "u = " << u;
        EXPECT_NEAR(density.cdf(density.inverse_cdf(u)), u, 1e-12) << "u = " << u;
    }
}

TEST(PiecewiseLinearDensity, MillionOrdinatesKeepExactPrefixMasses) {
    // Construction speed is shown by benchmarks/makevalue, not timed here.
    // What a linear-time build must still get right: every segment boundary
    // carries the prefix mass, summed here independently in long double.
    SplitMix64Uniform rng(17);
    const std::vector<double> y = random_ordinates(rng, 1000000, 0.1);
    PiecewiseLinearDensity density(y);
    ASSERT_EQ(density.size(), y.size());
    const std::size_t segments = y.size() - 1;
    std::vector<long double> prefix(y.size(), 0.0L);
    for (std::size_t i = 0; i < segments; ++i) prefix[i + 1] = prefix[i] + 0.5L * (y[i] + y[i + 1]);
    for (std::size_t i = 0; i <= segments; i += 99991) {
        const double t = static_cast<double>(i) / static_cast<double>(segments);
        const double expected = static_cast<double>(prefix[i] / prefix[segments]);
        EXPECT_NEAR(density.cdf(t), expected, 1e-10) << "boundary " << i;
    }
    for (int k = 0; k < 20; ++k) {
        const double u = rng.next();
        EXPECT_NEAR(density.cdf(density.inverse_cdf(u)), u, 1e-12) << "u = " << u;
    }
}

}  // namespace
}  // namespace massscene
