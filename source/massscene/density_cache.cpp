#include "massscene/density_cache.h"

#include <algorithm>

namespace massscene {

DensityCache::DensityCache(std::size_t capacity) : capacity_(std::max<std::size_t>(1, capacity)) {
    entries_.reserve(capacity_);
}

const PiecewiseLinearDensity& DensityCache::get(const void* array_key, std::uint64_t epoch, std::size_t n,
                                                const std::function<double(std::size_t)>& ordinate_at) {
    ++clock_;
    for (Entry& entry : entries_) {
        if (entry.key == array_key && entry.epoch == epoch && entry.n == n) {
            ++hits_;
            entry.last_used = clock_;
            return *entry.density;
        }
    }
    ++misses_;

    std::vector<double> ordinates(n);
    for (std::size_t i = 0; i < n; ++i) ordinates[i] = ordinate_at(i);
    auto density = std::make_unique<PiecewiseLinearDensity>(std::move(ordinates));

    Entry fresh{array_key, epoch, n, clock_, std::move(density)};
    if (entries_.size() < capacity_) {
        entries_.push_back(std::move(fresh));
        return *entries_.back().density;
    }
    auto oldest = std::min_element(entries_.begin(), entries_.end(),
                                   [](const Entry& a, const Entry& b) { return a.last_used < b.last_used; });
    *oldest = std::move(fresh);
    return *oldest->density;
}

void DensityCache::forget_array_holding(const void* address, std::size_t stride) {
    const char* const written = static_cast<const char*>(address);
    for (auto entry = entries_.begin(); entry != entries_.end(); ++entry) {
        const char* const begin = static_cast<const char*>(entry->key);
        if (written >= begin && written < begin + entry->n * stride) {
            entries_.erase(entry);
            return;
        }
    }
}

}  // namespace massscene
