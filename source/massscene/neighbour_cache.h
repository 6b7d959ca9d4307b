// Cache of neighbour indices by array, so nearest() and count_within() in a
// loop over a large array build the index once, as DensityCache does for
// makevalue()'s tables: an entry is dropped when an element of its array is
// written, and every entry when the caller's epoch moves (an array
// destroyed or filled by #read).
#ifndef MASSSCENE_NEIGHBOUR_CACHE_H
#define MASSSCENE_NEIGHBOUR_CACHE_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "massscene/neighbour_index.h"

namespace massscene {

class NeighbourCache {
  public:
    // Indices of a million points take 33 MB each: few are kept.
    static constexpr std::size_t kDefaultCapacity = 4;

    explicit NeighbourCache(std::size_t capacity = kDefaultCapacity);

    // The index for (array_key, array_epoch, n): cached if an entry matches,
    // otherwise built from point_at(0..n-1) and cached, evicting the least
    // recently used entry when full. Exceptions from point_at or the index
    // propagate (nothing is cached then). The reference stays valid until
    // the next get() or forget_array_holding().
    const NeighbourIndex& get(const void* array_key, std::uint64_t array_epoch, std::size_t n,
                              const std::function<Vec3(std::size_t)>& point_at);

    // An element was written at `address`: drop the entry whose array (n
    // elements of `stride` bytes from its key) holds it.
    void forget_array_holding(const void* address, std::size_t stride);

    std::size_t size() const { return entries_.size(); }
    std::uint64_t hits() const { return hits_; }
    std::uint64_t misses() const { return misses_; }

  private:
    struct Entry {
        const void* key;
        std::uint64_t epoch;
        std::size_t n;
        std::uint64_t last_used;
        std::unique_ptr<NeighbourIndex> index;
    };

    std::size_t capacity_;
    std::vector<Entry> entries_;
    std::uint64_t clock_ = 0;
    std::uint64_t hits_ = 0, misses_ = 0;
};

}  // namespace massscene

#endif  // MASSSCENE_NEIGHBOUR_CACHE_H
