// Cache of built densities, so makevalue() in a loop over a large array does
// not rebuild the cumulative table on every call (see ArrayCache).
#ifndef MASSSCENE_DENSITY_CACHE_H
#define MASSSCENE_DENSITY_CACHE_H

#include "massscene/array_cache.h"
#include "massscene/density_sampler.h"

namespace massscene {

// get() throws DensityErrorException for invalid ordinates (nothing is cached then).
class DensityCache : public ArrayCache<PiecewiseLinearDensity, double> {
  public:
    static constexpr std::size_t kDefaultCapacity = 8;
    explicit DensityCache(std::size_t capacity = kDefaultCapacity) : ArrayCache(capacity) {}
};

}  // namespace massscene

#endif  // MASSSCENE_DENSITY_CACHE_H
