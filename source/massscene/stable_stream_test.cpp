#include "massscene/stable_stream.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "massscene/testing/statistics.h"

namespace massscene {
namespace {

constexpr int kBins = 16;  // per axis: 256 cells of a pair
constexpr long kCandidates = 200000;

int bin(double u) { return std::min(kBins - 1, static_cast<int>(u * kBins)); }

// The first three uniforms of every candidate: an `inside` candidate's x, y, z.
std::vector<std::array<double, 3>> coordinates(std::uint64_t seed, long candidates) {
    StableStream s(seed);
    std::vector<std::array<double, 3>> out(static_cast<std::size_t>(candidates));
    for (long k = 0; k < candidates; ++k) {
        s.start_candidate(static_cast<std::uint64_t>(k));
        for (double& c : out[static_cast<std::size_t>(k)]) c = s.next();
    }
    return out;
}

// Pearson's chi-square of the pairs (a_i, b_i) over kBins x kBins equal cells.
testing::ChiSquareResult pair_test(const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<long> counts(kBins * kBins, 0);
    for (std::size_t i = 0; i < a.size(); ++i) ++counts[static_cast<std::size_t>(bin(a[i]) * kBins + bin(b[i]))];
    return testing::chi_square_test(counts, std::vector<double>(kBins * kBins, 1.0 / (kBins * kBins)));
}

TEST(StableStream, ACandidatesValuesDependOnSeedAndIndexOnly) {
    StableStream fresh(7), used(7);
    used.start_candidate(3);
    for (int i = 0; i < 1000; ++i) used.next();  // a candidate that drew a lot
    used.start_candidate(12);
    fresh.start_candidate(12);
    for (int i = 0; i < 50; ++i) ASSERT_EQ(used.next(), fresh.next()) << "value " << i << " of candidate 12";
    StableStream other(7);
    other.start_candidate(12);
    used.start_candidate(12);
    EXPECT_EQ(other.next(), used.next()) << "starting a candidate again restarts its stream";
    StableStream seed8(8);
    seed8.start_candidate(12);
    fresh.start_candidate(12);
    EXPECT_NE(seed8.next(), fresh.next()) << "another seed, another stream";
}

TEST(StableStream, KeysOfAMillionCandidatesAreDistinct) {
    const StableStream s(42);
    std::vector<std::uint64_t> keys(1000000);
    for (std::size_t k = 0; k < keys.size(); ++k) keys[k] = s.key(k);
    std::sort(keys.begin(), keys.end());
    EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end());
}

TEST(StableStream, ValuesLieInTheUnitInterval) {
    StableStream s(1);
    for (std::uint64_t k = 0; k < 1000; ++k) {
        s.start_candidate(k);
        for (int i = 0; i < 10; ++i) {
            const double u = s.next();
            ASSERT_GE(u, 0.0);
            ASSERT_LT(u, 1.0);
        }
    }
}

// Candidates k and k+1: every pair of their coordinates is independent and
// uniform on the unit square (chi-square, 255 degrees of freedom, p = 1e-6).
TEST(StableStream, ConsecutiveCandidatesHaveIndependentCoordinates) {
    const auto c = coordinates(2024, kCandidates + 1);
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            std::vector<double> a, b;
            for (long k = 0; k < kCandidates; ++k) {
                a.push_back(c[static_cast<std::size_t>(k)][i]);
                b.push_back(c[static_cast<std::size_t>(k + 1)][j]);
            }
            const auto r = pair_test(a, b);
            EXPECT_TRUE(r.passed()) << "coordinate " << i << " of candidate k against " << j << " of k+1: "
                                    << r.describe();
        }
    }
}

TEST(StableStream, CoordinatesOfOneCandidateAreIndependent) {
    const auto c = coordinates(99, kCandidates);
    for (int i = 0; i < 3; ++i) {
        std::vector<double> a, b;
        for (const auto& p : c) a.push_back(p[i]), b.push_back(p[(i + 1) % 3]);
        const auto r = pair_test(a, b);
        EXPECT_TRUE(r.passed()) << "coordinates " << i << " and " << (i + 1) % 3 << ": " << r.describe();
    }
}

// Seeds s and s+1 (frames of an animation often use consecutive seeds).
TEST(StableStream, NeighbouringSeedsAreIndependent) {
    const auto c0 = coordinates(5, kCandidates), c1 = coordinates(6, kCandidates);
    std::vector<double> a, b;
    for (long k = 0; k < kCandidates; ++k)
        a.push_back(c0[static_cast<std::size_t>(k)][0]), b.push_back(c1[static_cast<std::size_t>(k)][0]);
    const auto r = pair_test(a, b);
    EXPECT_TRUE(r.passed()) << "x of seed 5 against x of seed 6, candidate by candidate: " << r.describe();
}

// Lag-one correlation of x over candidates: |r| within 4.5 standard errors.
TEST(StableStream, NoCorrelationBetweenConsecutiveCandidates) {
    const auto c = coordinates(77, kCandidates + 1);
    double sa = 0, sb = 0, sab = 0, saa = 0, sbb = 0;
    for (long k = 0; k < kCandidates; ++k) {
        const double a = c[static_cast<std::size_t>(k)][0] - 0.5, b = c[static_cast<std::size_t>(k + 1)][0] - 0.5;
        sa += a, sb += b, sab += a * b, saa += a * a, sbb += b * b;
    }
    const double n = kCandidates;
    const double r = (sab - sa * sb / n) / std::sqrt((saa - sa * sa / n) * (sbb - sb * sb / n));
    EXPECT_LT(std::fabs(r), 4.5 / std::sqrt(n)) << "correlation " << r;
}

}  // namespace
}  // namespace massscene
