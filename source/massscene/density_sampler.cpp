#include "massscene/density_sampler.h"

#include <algorithm>
#include <cmath>

namespace massscene {

DensityError validate_ordinates(const double* y, std::size_t n) {
    if (n < 2) return DensityError::TooFewOrdinates;
    bool any_positive = false;
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(y[i])) return DensityError::NonFiniteOrdinate;
        if (y[i] < 0) return DensityError::NegativeOrdinate;
        any_positive = any_positive || y[i] > 0;
    }
    return any_positive ? DensityError::None : DensityError::AllZero;
}

const char* describe(DensityError error) {
    switch (error) {
        case DensityError::None: return "valid density";
        case DensityError::TooFewOrdinates: return "fewer than 2 ordinates";
        case DensityError::NegativeOrdinate: return "a negative ordinate";
        case DensityError::NonFiniteOrdinate: return "an ordinate that is not a finite number";
        case DensityError::AllZero: return "all ordinates are zero";
    }
    return "unknown density error";
}

PiecewiseLinearDensity::PiecewiseLinearDensity(std::vector<double> ordinates)
    : ordinates_(std::move(ordinates)) {
    const DensityError error = validate_ordinates(ordinates_.data(), ordinates_.size());
    if (error != DensityError::None) throw DensityErrorException(error);

    const double largest = *std::max_element(ordinates_.begin(), ordinates_.end());
    for (double& y : ordinates_) y /= largest;

    const std::size_t segments = ordinates_.size() - 1;
    cumulative_.resize(segments + 1);
    cumulative_[0] = 0;
    for (std::size_t i = 0; i < segments; ++i)
        cumulative_[i + 1] = cumulative_[i] + 0.5 * (ordinates_[i] + ordinates_[i + 1]);

    std::size_t first = 0;
    while (cumulative_[first + 1] == 0) ++first;
    std::size_t last = segments - 1;
    while (cumulative_[last + 1] == cumulative_[last]) --last;
    support_begin_ = static_cast<double>(first) / segments;
    support_end_ = static_cast<double>(last + 1) / segments;
}

double PiecewiseLinearDensity::solve_in_segment(std::size_t i, double mass) const {
    // Mass up to offset x: a x + (b - a) x^2 / 2 = mass. The root is written as
    // 2 mass / (a + sqrt(...)) so a near-zero slope causes no cancellation; the
    // denominator is positive whenever mass > 0 because a, b >= 0.
    if (mass <= 0) return 0;
    const double a = ordinates_[i], b = ordinates_[i + 1];
    const double discriminant = std::max(0.0, a * a + 2 * (b - a) * mass);
    const double x = 2 * mass / (a + std::sqrt(discriminant));
    return std::clamp(x, 0.0, 1.0);
}

double PiecewiseLinearDensity::inverse_cdf(double u) const {
    if (!(u > 0)) return support_begin_;  // also catches NaN
    if (u >= 1) return support_end_;
    const double target = u * cumulative_.back();
    // First segment whose cumulative end reaches the target; it has positive
    // mass, since a zero-mass segment would have let an earlier one qualify.
    const auto end = std::lower_bound(cumulative_.begin() + 1, cumulative_.end(), target);
    const std::size_t i = static_cast<std::size_t>(end - cumulative_.begin()) - 1;
    const double x = solve_in_segment(i, target - cumulative_[i]);
    const double segments = static_cast<double>(ordinates_.size() - 1);
    return std::clamp((static_cast<double>(i) + x) / segments, support_begin_, support_end_);
}

double PiecewiseLinearDensity::cdf(double t) const {
    if (!(t > 0)) return 0;
    if (t >= 1) return 1;
    const std::size_t segments = ordinates_.size() - 1;
    const double s = t * static_cast<double>(segments);
    const std::size_t i = std::min(static_cast<std::size_t>(s), segments - 1);
    const double x = s - static_cast<double>(i);
    const double a = ordinates_[i], b = ordinates_[i + 1];
    const double mass = cumulative_[i] + a * x + 0.5 * (b - a) * x * x;
    return std::min(1.0, mass / cumulative_.back());
}

double PiecewiseLinearDensity::pdf(double t) const {
    if (t < 0 || t > 1) return 0;
    const std::size_t segments = ordinates_.size() - 1;
    const double s = t * static_cast<double>(segments);
    const std::size_t i = std::min(static_cast<std::size_t>(s), segments - 1);
    const double x = s - static_cast<double>(i);
    const double y = ordinates_[i] + (ordinates_[i + 1] - ordinates_[i]) * x;
    // The total mass in t-units is cumulative_.back() / segments.
    return y * static_cast<double>(segments) / cumulative_.back();
}

double PiecewiseLinearDensity::sample(double u, double centre, double dispersion) const {
    if (dispersion == 0) return centre;
    return centre - dispersion + 2 * dispersion * inverse_cdf(u);
}

}  // namespace massscene
