// Thresholds for the statistical tests, derived from the distributions
// rather than tuned until a test passes.
#ifndef MASSSCENE_TESTING_STATISTICS_H
#define MASSSCENE_TESTING_STATISTICS_H

#include <string>
#include <vector>

namespace massscene::testing {

// Significance of every statistical test: a correct sampler fails one in a million runs.
constexpr double kSignificance = 1e-6;

// z with P(Z > z) = p for a standard normal Z.
double normal_upper_quantile(double p);

// x with P(X > x) = p for X chi-square with `dof` degrees of freedom
// (Wilson-Hilferty approximation, good to a few per cent from dof = 3 on).
double chi_square_upper_quantile(int dof, double p);

struct ChiSquareResult {
    double statistic = 0;
    int dof = 0;
    double threshold = 0;   // upper quantile at kSignificance
    bool impossible_bin = false;  // a count in a bin of zero probability
    bool passed() const { return !impossible_bin && statistic <= threshold; }
    std::string describe() const;
};

// Pearson's test of counts against bin probabilities (which sum to 1).
ChiSquareResult chi_square_test(const std::vector<long>& counts, const std::vector<double>& probabilities);

// 4.5 sigma of a binomial count: the usual bound for a single share.
double binomial_tolerance(long draws, double probability);

// Index of the equal-area cell of the unit sphere holding unit vector d:
// z_bins bands of equal height (Archimedes) times `sectors` of azimuth.
int sphere_cell(double dx, double dy, double dz, int z_bins, int sectors);

}  // namespace massscene::testing

#endif  // MASSSCENE_TESTING_STATISTICS_H
