#include "massscene/glibc_merge_sort.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "massscene/uniform_source.h"

namespace massscene {
namespace {

// Items sorted by key; the index tells equal keys apart, so a permutation
// that differs from qsort's shows.
struct Item {
    float key;
    int index;
};

// POV-Ray's compboxes: -1, 0, or 1, and 1 whenever a NaN is involved.
int compare_keys(const Item& a, const Item& b) {
    if (a.key < b.key) return -1;
    if (a.key == b.key) return 0;
    return 1;
}

extern "C" int compare_for_qsort(const void* a, const void* b) {
    return compare_keys(*static_cast<const Item*>(a), *static_cast<const Item*>(b));
}

void expect_same_as_qsort(std::vector<Item> items) {
    std::vector<Item> by_qsort = items;
    if (!by_qsort.empty())  // qsort's array must not be null, even when empty
        std::qsort(by_qsort.data(), by_qsort.size(), sizeof(Item), compare_for_qsort);
    glibc_merge_sort(items.data(), items.size(), compare_keys);
    ASSERT_EQ(items.size(), by_qsort.size());
    for (std::size_t k = 0; k < items.size(); ++k)
        ASSERT_EQ(items[k].index, by_qsort[k].index) << "position " << k << " of " << items.size();
}

std::vector<Item> draw(std::size_t n, int distinct_keys, double nan_share, std::uint64_t seed) {
    SplitMix64Uniform rng(seed);
    std::vector<Item> items(n);
    for (std::size_t k = 0; k < n; ++k) {
        const bool nan = rng.next() < nan_share;
        items[k].key = nan ? std::numeric_limits<float>::quiet_NaN()
                           : static_cast<float>(std::floor(rng.next() * distinct_keys));
        items[k].index = static_cast<int>(k);
    }
    return items;
}

// Many ties: a stable sort is determined, so this checks stability.
TEST(GlibcMergeSort, TiesAsQsort) {
    for (std::size_t n : {0u, 1u, 2u, 3u, 7u, 64u, 127u, 1000u, 100000u})
        expect_same_as_qsort(draw(n, 10, 0.0, 1 + n));
}

// NaN keys make the comparator inconsistent: only the same comparisons in
// the same order give qsort's permutation.
TEST(GlibcMergeSort, InconsistentComparatorAsQsort) {
    for (std::size_t n : {5u, 33u, 1000u, 50000u}) expect_same_as_qsort(draw(n, 50, 0.2, 7 + n));
}

// The premise of POV-Ray's bounding sort (bbox_sort.cpp): without a NaN
// any stable sort gives qsort's permutation, ties and all.
TEST(GlibcMergeSort, StableSortAsQsortWithoutNan) {
    for (std::size_t n : {2u, 100u, 1000u, 100000u}) {
        std::vector<Item> items = draw(n, 7, 0.0, 3 + n);
        std::vector<Item> by_qsort = items;
        std::qsort(by_qsort.data(), by_qsort.size(), sizeof(Item), compare_for_qsort);
        std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.key < b.key; });
        for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(items[k].index, by_qsort[k].index) << "position " << k;
    }
}

TEST(GlibcMergeSort, DistinctKeysSorted) {
    std::vector<Item> items = draw(20000, 1 << 30, 0.0, 99);
    glibc_merge_sort(items.data(), items.size(), compare_keys);
    for (std::size_t k = 1; k < items.size(); ++k) ASSERT_LE(items[k - 1].key, items[k].key);
}

}  // namespace
}  // namespace massscene
