// Cache of built densities, so makevalue() in a loop over a large array does
// not rebuild the cumulative table on every call.
#ifndef MASSSCENE_DENSITY_CACHE_H
#define MASSSCENE_DENSITY_CACHE_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "massscene/density_sampler.h"

namespace massscene {

class DensityCache {
  public:
    static constexpr std::size_t kDefaultCapacity = 8;

    explicit DensityCache(std::size_t capacity = kDefaultCapacity);

    // array_epoch: a counter the caller bumps whenever an array may have
    // been destroyed or filled behind its back (so a key may name another
    // array now); entries built under another epoch are never returned.
    //
    // The density for (array_key, array_epoch, n): cached if an entry
    // matches, otherwise built from ordinate_at(0..n-1) and cached, evicting
    // the least recently used entry when full. Throws DensityErrorException
    // for invalid ordinates (nothing is cached then); exceptions from
    // ordinate_at propagate. The reference stays valid until the next get().
    const PiecewiseLinearDensity& get(const void* array_key, std::uint64_t array_epoch, std::size_t n,
                                      const std::function<double(std::size_t)>& ordinate_at);

    // An element was written at `address`: drop the entry whose key is the
    // start of an array of `n` elements of `stride` bytes holding it. Other
    // arrays keep their tables, so a loop filling a histogram does not make
    // every makevalue() rebuild.
    void forget_array_holding(const void* address, std::size_t stride);

    std::size_t size() const { return entries_.size(); }
    std::size_t capacity() const { return capacity_; }
    std::uint64_t hits() const { return hits_; }
    std::uint64_t misses() const { return misses_; }

  private:
    struct Entry {
        const void* key;
        std::uint64_t epoch;
        std::size_t n;
        std::uint64_t last_used;
        std::unique_ptr<PiecewiseLinearDensity> density;
    };

    std::size_t capacity_;
    std::vector<Entry> entries_;  // few entries: a linear scan beats any index
    std::uint64_t clock_ = 0;
    std::uint64_t hits_ = 0, misses_ = 0;
};

}  // namespace massscene

#endif  // MASSSCENE_DENSITY_CACHE_H
