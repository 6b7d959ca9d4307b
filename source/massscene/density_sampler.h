// makevalue(): random values with a user-given piecewise-linear density.
//
// The ordinates y_0..y_(n-1) sit at equidistant abscissae t_i = i / (n - 1)
// on the unit interval; between them the density is linear. A value is the
// exact inverse of the normalised cumulative distribution applied to one
// uniform u, then mapped to [centre - dispersion, centre + dispersion].
#ifndef MASSSCENE_DENSITY_SAMPLER_H
#define MASSSCENE_DENSITY_SAMPLER_H

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace massscene {

enum class DensityError { None, TooFewOrdinates, NegativeOrdinate, NonFiniteOrdinate, AllZero };

// Checks, in this order: n >= 2, every ordinate finite, none negative, not all zero.
DensityError validate_ordinates(const double* y, std::size_t n);

// Human-readable text for a parse error message, e.g. "fewer than 2 ordinates".
const char* describe(DensityError error);

// Thrown by PiecewiseLinearDensity (and so by DensityCache::get) for invalid ordinates.
class DensityErrorException : public std::invalid_argument {
  public:
    explicit DensityErrorException(DensityError error)
        : std::invalid_argument(describe(error)), error_(error) {}
    DensityError error() const { return error_; }

  private:
    DensityError error_;
};

class PiecewiseLinearDensity {
  public:
    // O(n). Throws DensityErrorException unless validate_ordinates() accepts them.
    explicit PiecewiseLinearDensity(std::vector<double> ordinates);

    // inf{t : F(t) >= u} for u in (0, 1]; u = 0 gives the left end of the
    // support, u = 1 its right end; u is clamped to [0, 1]. O(log n).
    double inverse_cdf(double u) const;

    // Normalised cumulative distribution and density on t in [0, 1].
    double cdf(double t) const;
    double pdf(double t) const;

    // centre - dispersion + 2 dispersion inverse_cdf(u); exactly centre when dispersion == 0.
    double sample(double u, double centre, double dispersion) const;

    std::size_t size() const { return ordinates_.size(); }

  private:
    // Offset x in [0, 1] within segment i at which the segment's mass reaches `mass`.
    double solve_in_segment(std::size_t i, double mass) const;

    // Ordinates scaled so the largest is 1: masses cannot overflow, whatever the user's scale.
    std::vector<double> ordinates_;
    // cumulative_[i] = mass of segments 0..i-1, in units of the segment width.
    std::vector<double> cumulative_;
    double support_begin_ = 0, support_end_ = 1;
};

}  // namespace massscene

#endif  // MASSSCENE_DENSITY_SAMPLER_H
