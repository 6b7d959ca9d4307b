// Times the layout's use of SpatialHash (query, insert if free) at 100 000
// and 1 000 000 candidates with a constant density of points, and prints
// t(1M) / t(100k); expected constant cost per query means a ratio near 10.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "massscene/spatial_hash.h"
#include "massscene/uniform_source.h"

namespace {

double seconds_for(long candidates, std::size_t& placed) {
    using massscene::Vec3;
    const double min_distance = 1.0;
    // About one candidate per cubic cell, whatever the count.
    const double side = std::cbrt(static_cast<double>(candidates)) * min_distance;
    massscene::SplitMix64Uniform rng(42);
    massscene::SpatialHash hash(min_distance);
    const auto start = std::chrono::steady_clock::now();
    for (long k = 0; k < candidates; ++k) {
        const Vec3 p(rng.next() * side, rng.next() * side, rng.next() * side);
        if (!hash.has_point_within(p)) hash.insert(p);
    }
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    placed = hash.size();
    return elapsed.count();
}

}  // namespace

int main() {
    std::size_t placed_small = 0, placed_large = 0;
    double small = 1e300, large = 1e300;
    for (int rep = 0; rep < 5; ++rep) {
        small = std::fmin(small, seconds_for(100000, placed_small));
        large = std::fmin(large, seconds_for(1000000, placed_large));
    }
    std::printf("100k candidates: %.4f s (%zu placed)\n", small, placed_small);
    std::printf("1M candidates:   %.4f s (%zu placed)\n", large, placed_large);
    std::printf("ratio t(1M)/t(100k) = %.2f (limit 11)\n", large / small);
    return large / small <= 11.0 ? 0 : 1;
}
