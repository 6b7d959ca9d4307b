#include "massscene/density_cache.h"

#include <gtest/gtest.h>

namespace massscene {
namespace {

// An array as the parser would hand it over, counting the ordinates read.
struct FakeArray {
    std::vector<double> values;
    mutable int reads = 0;

    std::function<double(std::size_t)> reader() const {
        return [this](std::size_t i) {
            ++reads;
            return values.at(i);
        };
    }
    const PiecewiseLinearDensity& from(DensityCache& cache, std::uint64_t epoch) const {
        return cache.get(this, epoch, values.size(), reader());
    }
};

TEST(DensityCache, SecondCallIsAHit) {
    DensityCache cache;
    FakeArray ramp{{0.0, 1.0}};
    const PiecewiseLinearDensity& first = ramp.from(cache, 1);
    const PiecewiseLinearDensity& second = ramp.from(cache, 1);
    EXPECT_EQ(&first, &second) << "a matching entry must be returned as is";
    EXPECT_EQ(ramp.reads, 2) << "ordinates are read once, on the miss";
    EXPECT_EQ(cache.hits(), 1u);
    EXPECT_EQ(cache.misses(), 1u);
    EXPECT_NEAR(second.inverse_cdf(0.25), 0.5, 1e-15);
}

TEST(DensityCache, NewEpochRebuilds) {
    DensityCache cache;
    FakeArray array{{0.0, 1.0}};
    array.from(cache, 5);
    array.values = {1.0, 0.0};
    const PiecewiseLinearDensity& rebuilt = array.from(cache, 6);
    EXPECT_EQ(cache.misses(), 2u) << "a changed epoch must not hit";
    EXPECT_NEAR(rebuilt.inverse_cdf(0.75), 0.5, 1e-15) << "the rebuilt density uses the new ordinates";
}

TEST(DensityCache, KeyAndSizeDistinguishEntries) {
    DensityCache cache;
    FakeArray a{{1.0, 1.0}}, b{{1.0, 1.0, 1.0}};
    a.from(cache, 0);
    b.from(cache, 0);
    cache.get(&a, 0, 3, [](std::size_t) { return 1.0; });
    EXPECT_EQ(cache.misses(), 3u) << "another key or another n is another entry";
    EXPECT_EQ(cache.size(), 3u);
}

TEST(DensityCache, EvictsLeastRecentlyUsed) {
    DensityCache cache(3);
    FakeArray a{{1.0, 1.0}}, b{{1.0, 2.0}}, c{{2.0, 1.0}}, d{{0.0, 1.0}};
    a.from(cache, 0);
    b.from(cache, 0);
    c.from(cache, 0);
    a.from(cache, 0);  // a is now more recent than b
    d.from(cache, 0);  // evicts b
    EXPECT_EQ(cache.size(), 3u);
    const int reads_before = a.reads + c.reads + d.reads;
    a.from(cache, 0);
    c.from(cache, 0);
    d.from(cache, 0);
    EXPECT_EQ(a.reads + c.reads + d.reads, reads_before) << "a, c and d must still be cached";
    b.from(cache, 0);
    EXPECT_EQ(b.reads, 4) << "b was least recently used and must have been evicted";
}

TEST(DensityCache, InvalidOrdinatesThrowAndAreNotCached) {
    DensityCache cache;
    FakeArray bad{{1.0, -2.0, 1.0}};
    try {
        bad.from(cache, 0);
        FAIL() << "a negative ordinate was accepted";
    } catch (const DensityErrorException& e) {
        EXPECT_EQ(e.error(), DensityError::NegativeOrdinate) << e.what();
    }
    EXPECT_EQ(cache.size(), 0u);
    EXPECT_THROW(bad.from(cache, 0), DensityErrorException) << "a failure must not be cached as success";
}

TEST(DensityCache, ElementWriteForgetsOnlyItsArray) {
    DensityCache cache;
    std::vector<double> slots_a{0.0, 1.0, 1.0}, slots_b{1.0, 0.0};
    const auto read_a = [&](std::size_t i) { return slots_a.at(i); };
    const auto read_b = [&](std::size_t i) { return slots_b.at(i); };
    cache.get(slots_a.data(), 1, slots_a.size(), read_a);
    cache.get(slots_b.data(), 1, slots_b.size(), read_b);

    cache.forget_array_holding(&slots_a[2], sizeof(double));
    EXPECT_EQ(cache.size(), 1u) << "only the array holding the written element is dropped";
    cache.get(slots_b.data(), 1, slots_b.size(), read_b);
    EXPECT_EQ(cache.hits(), 1u) << "the other array keeps its table";

    cache.forget_array_holding(&slots_a[2] + 1, sizeof(double));
    EXPECT_EQ(cache.size(), 1u) << "an address past the array's end belongs to no entry";
}

}  // namespace
}  // namespace massscene
