// glibc's qsort, as Debian 12's libc runs it for arrays that fit in memory:
// a top-down merge sort that halves n as n/2 and n - n/2 and, merging,
// takes from the left run unless compare(left, right) > 0. Sorting with
// the same comparisons in the same order gives the same permutation, even
// for a comparator that is not a strict weak order (a NaN key), so a
// caller may replace qsort by this and an inlined comparator and keep
// upstream's results bit for bit (POV-Ray's bounding trees: patch 0015).
#ifndef MASSSCENE_GLIBC_MERGE_SORT_H
#define MASSSCENE_GLIBC_MERGE_SORT_H

#include <cstddef>
#include <vector>

namespace massscene {

namespace detail {

// Sorts a[0, n) using tmp[0, n) as scratch; compare returns <0, 0, >0.
template <typename T, typename Compare>
void glibc_msort(T* a, std::size_t n, T* tmp, Compare& compare) {
    if (n <= 1) return;
    const std::size_t n1 = n / 2;
    const std::size_t n2 = n - n1;
    T* b1 = a;
    T* b2 = a + n1;
    glibc_msort(b1, n1, tmp, compare);
    glibc_msort(b2, n2, tmp, compare);
    std::size_t left = n1, right = n2;
    T* out = tmp;
    while (left > 0 && right > 0) {
        if (compare(*b1, *b2) <= 0) {
            *out++ = *b1++;
            --left;
        } else {
            *out++ = *b2++;
            --right;
        }
    }
    while (left > 0) {
        *out++ = *b1++;
        --left;
    }
    // What is left of the right run is already in place.
    for (std::size_t k = 0; k < n - right; ++k) a[k] = tmp[k];
}

}  // namespace detail

// Sorts a[0, n) as glibc's qsort(a, n, sizeof(T), compare) does when it
// merge-sorts; compare(const T&, const T&) returns <0, 0 or >0.
template <typename T, typename Compare>
void glibc_merge_sort(T* a, std::size_t n, Compare compare) {
    if (n <= 1) return;
    std::vector<T> tmp(n);
    detail::glibc_msort(a, n, tmp.data(), compare);
}

}  // namespace massscene

#endif  // MASSSCENE_GLIBC_MERGE_SORT_H
