#include "massscene/neighbour_cache.h"

#include <algorithm>

namespace massscene {

NeighbourCache::NeighbourCache(std::size_t capacity) : capacity_(std::max<std::size_t>(1, capacity)) {
    entries_.reserve(capacity_);
}

const NeighbourIndex& NeighbourCache::get(const void* array_key, std::uint64_t epoch, std::size_t n,
                                          const std::function<Vec3(std::size_t)>& point_at) {
    ++clock_;
    for (Entry& entry : entries_) {
        if (entry.key == array_key && entry.epoch == epoch && entry.n == n) {
            ++hits_;
            entry.last_used = clock_;
            return *entry.index;
        }
    }
    ++misses_;
    std::vector<Vec3> points(n);
    for (std::size_t i = 0; i < n; ++i) points[i] = point_at(i);
    Entry fresh{array_key, epoch, n, clock_, std::make_unique<NeighbourIndex>(points)};
    // Entries of an older epoch can never match again.
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [epoch](const Entry& e) { return e.epoch != epoch; }),
                   entries_.end());
    if (entries_.size() < capacity_) {
        entries_.push_back(std::move(fresh));
        return *entries_.back().index;
    }
    auto oldest = std::min_element(entries_.begin(), entries_.end(),
                                   [](const Entry& a, const Entry& b) { return a.last_used < b.last_used; });
    *oldest = std::move(fresh);
    return *oldest->index;
}

void NeighbourCache::forget_array_holding(const void* address, std::size_t stride) {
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
