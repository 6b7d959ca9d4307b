#include "massscene/testing/statistics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace massscene::testing {

double normal_upper_quantile(double p) {
    double lo = -40, hi = 40;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(mid / std::sqrt(2.0)) > p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double chi_square_upper_quantile(int dof, double p) {
    const double k = dof;
    const double spread = 2.0 / (9.0 * k);
    const double cube_root = 1 - spread + normal_upper_quantile(p) * std::sqrt(spread);
    return k * cube_root * cube_root * cube_root;
}

std::string ChiSquareResult::describe() const {
    std::ostringstream out;
    out << "chi-square " << statistic << " with " << dof << " dof, threshold " << threshold
        << (impossible_bin ? ", and a count in a bin of zero probability" : "");
    return out.str();
}

ChiSquareResult chi_square_test(const std::vector<long>& counts, const std::vector<double>& probabilities) {
    long total = 0;
    for (long c : counts) total += c;
    ChiSquareResult result;
    int bins = 0;
    for (std::size_t i = 0; i < counts.size(); ++i) {
        if (probabilities[i] <= 0) {
            result.impossible_bin = result.impossible_bin || counts[i] > 0;
            continue;
        }
        const double expected = total * probabilities[i];
        result.statistic += (counts[i] - expected) * (counts[i] - expected) / expected;
        ++bins;
    }
    result.dof = bins - 1;
    result.threshold = chi_square_upper_quantile(result.dof, kSignificance);
    return result;
}

double binomial_tolerance(long draws, double probability) {
    return 4.5 * std::sqrt(draws * probability * (1 - probability));
}

int sphere_cell(double dx, double dy, double dz, int z_bins, int sectors) {
    const double pi = 3.14159265358979323846;
    const int band = std::min(z_bins - 1, std::max(0, static_cast<int>((dz + 1) / 2 * z_bins)));
    const int sector = std::min(sectors - 1, std::max(0, static_cast<int>((std::atan2(dy, dx) + pi) / (2 * pi) * sectors)));
    return band * sectors + sector;
}

}  // namespace massscene::testing
