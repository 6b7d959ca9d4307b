#include "massscene/placement/alias_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace massscene {

AliasTable::AliasTable(const std::vector<double>& weights) {
    const std::size_t n = weights.size();
    for (double w : weights)
        if (!(w >= 0) || !std::isfinite(w)) throw std::invalid_argument("alias weights must be finite and >= 0");
    for (double w : weights) total_ += w;
    if (!(total_ > 0)) throw std::invalid_argument("alias weights need one positive weight");
    keep_.assign(n, 1.0);
    alias_.resize(n);
    std::vector<double> scaled(n);
    std::vector<std::size_t> small, large;
    for (std::size_t i = 0; i < n; ++i) {
        alias_[i] = i;
        scaled[i] = weights[i] * static_cast<double>(n) / total_;
        (scaled[i] < 1 ? small : large).push_back(i);
    }
    while (!small.empty() && !large.empty()) {
        const std::size_t s = small.back(), l = large.back();
        small.pop_back();
        keep_[s] = scaled[s];
        alias_[s] = l;
        scaled[l] -= 1 - scaled[s];
        if (scaled[l] < 1) {
            large.pop_back();
            small.push_back(l);
        }
    }
    // What is left has scaled weight 1 up to rounding: keep it whole, but a
    // column of weight 0 must never keep itself.
    const std::size_t positive =
        static_cast<std::size_t>(std::find_if(weights.begin(), weights.end(), [](double w) { return w > 0; }) -
                                 weights.begin());
    for (std::size_t i : large) keep_[i] = 1.0;
    for (std::size_t i : small) {
        keep_[i] = weights[i] > 0 ? 1.0 : 0.0;
        if (weights[i] == 0) alias_[i] = positive;
    }
}

std::size_t AliasTable::draw(double u) const {
    const double x = u * static_cast<double>(alias_.size());
    const std::size_t column = std::min(alias_.size() - 1, static_cast<std::size_t>(x));  // u = 1: the last
    return (x - static_cast<double>(column)) < keep_[column] ? column : alias_[column];
}

}  // namespace massscene
