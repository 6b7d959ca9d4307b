#include "massscene/stable_stream.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "massscene/layout_run.h"
#include "massscene/testing/statistics.h"
#include "massscene/testing/test_shapes.h"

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

// A stable layout run: candidate number -> point, for the candidates the
// "macro" kept; refuse(k) says which it refuses.
template <typename Refuse>
std::map<long, Vec3> stable_run(const LayoutParams& params, const Geometry& shape, std::uint64_t seed,
                                Refuse refuse, std::map<long, Vec3>* refused = nullptr) {
    StableStream uniforms(seed);
    LayoutRun run(params, shape, uniforms);
    std::map<long, Vec3> kept;
    Candidate c;
    while (run.next_candidate(c)) {
        const long k = run.tries_total() - 1;  // the candidate number: the Index of a stable layout
        if (refuse(k)) {
            if (refused) (*refused)[k] = c.point;
            run.reject();
        } else {
            kept[k] = c.point;
            run.accept();
        }
    }
    return kept;
}

LayoutParams stable_params(Placement placement, long count, double min_distance = 0) {
    LayoutParams p;
    p.placement = placement;
    p.count = count;
    p.min_distance = min_distance;
    return p;
}

TEST(StableLayout, RefusingSomePointsMovesNoOther) {
    const testing::Sphere ball({0, 0, 0}, 1);
    for (Placement placement : {Placement::Inside, Placement::OnTop, Placement::SurfaceUniform}) {
        const LayoutParams p = stable_params(placement, 300);
        const auto all = stable_run(p, ball, 7, [](long) { return false; });
        const auto thinned = stable_run(p, ball, 7, [](long k) { return k % 3 == 0; });
        std::size_t common = 0;
        for (const auto& [k, point] : thinned) {
            const auto same = all.find(k);
            if (same == all.end()) continue;  // beyond the first run's count
            ++common;
            ASSERT_EQ(same->second, point) << "candidate " << k << ", " << placement_name(placement);
        }
        EXPECT_GT(common, 150u) << placement_name(placement);
    }
}

TEST(StableLayout, RaisingTheCountKeepsTheFirstPoints) {
    const testing::Sphere ball({0, 0, 0}, 1);
    const auto few = stable_run(stable_params(Placement::SurfaceUniform, 100, 0.05), ball, 3, [](long) { return false; });
    const auto more = stable_run(stable_params(Placement::SurfaceUniform, 200, 0.05), ball, 3, [](long) { return false; });
    ASSERT_EQ(few.size(), 100u);
    for (const auto& [k, point] : few) {
        const auto same = more.find(k);
        ASSERT_NE(same, more.end()) << "candidate " << k;
        EXPECT_EQ(same->second, point) << "candidate " << k;
    }
}

// With min_distance a point may appear or disappear only within min_distance
// of an earlier point that appeared or disappeared (or was refused).
TEST(StableLayout, WithMinDistanceChangesStayNearChanges) {
    const testing::Sphere ball({0, 0, 0}, 1);
    const double d = 0.15;
    const LayoutParams p = stable_params(Placement::Inside, 150, d);
    const auto all = stable_run(p, ball, 11, [](long) { return false; });
    std::map<long, Vec3> refused;
    const auto thinned = stable_run(p, ball, 11, [](long k) { return k % 3 == 0; }, &refused);
    const long last = std::min(all.rbegin()->first, thinned.rbegin()->first);  // both runs drew this far
    std::map<long, Vec3> changed = refused;
    for (const auto& [k, point] : all)
        if (k <= last && !thinned.count(k) && !refused.count(k)) changed[k] = point;
    for (const auto& [k, point] : thinned)
        if (k <= last && !all.count(k)) changed[k] = point;
    std::size_t checked = 0;
    for (const auto& [k, point] : changed) {
        if (refused.count(k)) continue;
        bool near_earlier_change = false;
        for (const auto& [j, q] : changed) {
            if (j >= k) break;
            if (length(q - point) < d) near_earlier_change = true;
        }
        EXPECT_TRUE(near_earlier_change) << "candidate " << k << " changed with no earlier change within " << d;
        ++checked;
    }
    EXPECT_GT(checked, 0u) << "the refusals should have changed something";
}

TEST(StableLayout, WithoutStableEachTryDrawsFromTheRunningStream) {
    SplitMix64Uniform a(5), b(5);
    a.begin_candidate(10);  // no effect on an ordinary source
    EXPECT_EQ(a.next(), b.next());
}

}  // namespace
}  // namespace massscene
