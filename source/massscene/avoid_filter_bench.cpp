// Times the cost per candidate of `avoid POINTS distance D` with 100 000
// avoided points against min_distance D over 100 000 accepted points (the
// hash a layout builds as it goes), at the same density of points, and
// prints the ratio; the contract asks avoid to cost no more.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "massscene/avoid_filter.h"
#include "massscene/spatial_hash.h"
#include "massscene/uniform_source.h"

namespace {

using massscene::Vec3;

constexpr long kPoints = 100000, kQueries = 2000000;
constexpr double kD = 1.0;

double side() { return std::cbrt(static_cast<double>(kPoints) * 4) * kD; }  // a point per 4 cells

std::vector<Vec3> points(std::uint64_t seed) {
    massscene::SplitMix64Uniform rng(seed);
    std::vector<Vec3> p(kPoints);
    for (Vec3& v : p) v = Vec3(rng.next() * side(), rng.next() * side(), rng.next() * side());
    return p;
}

template <typename Query>
double seconds_per_query(Query query, long& hits) {
    massscene::SplitMix64Uniform rng(7);
    hits = 0;
    const auto start = std::chrono::steady_clock::now();
    for (long k = 0; k < kQueries; ++k) hits += query(Vec3(rng.next() * side(), rng.next() * side(), rng.next() * side()));
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / kQueries;
}

}  // namespace

int main() {
    const std::vector<Vec3> set = points(1);
    massscene::AvoidFilter avoid;
    avoid.add_points(set, kD);
    massscene::SpatialHash accepted(kD);
    for (const Vec3& p : points(2)) accepted.insert(p);
    double a = 1e300, m = 1e300;
    long hits_a = 0, hits_m = 0;
    for (int rep = 0; rep < 5; ++rep) {
        a = std::fmin(a, seconds_per_query([&](const Vec3& p) { return !avoid.allows(p); }, hits_a));
        m = std::fmin(m, seconds_per_query([&](const Vec3& p) { return accepted.has_point_within(p); }, hits_m));
    }
    std::printf("avoid POINTS (100 000): %.1f ns per candidate (%ld refused)\n", a * 1e9, hits_a);
    std::printf("min_distance (100 000): %.1f ns per candidate (%ld refused)\n", m * 1e9, hits_m);
    std::printf("ratio avoid / min_distance = %.2f (limit 1.25)\n", a / m);
    return a / m <= 1.25 ? 0 : 1;
}
