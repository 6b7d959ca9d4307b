// Minimum-distance test for layouts: expected constant work per query,
// however many points have been accepted.
//
// A uniform grid of cells of side min_distance; two points closer than
// min_distance lie in neighbouring cells, so a query looks at the 3x3x3
// cells around it. Cells hash to buckets, each a chain of points; the cells
// of one z column get consecutive buckets, so a query reads nine short runs
// of bucket heads. No cell key is stored: a point of another cell met in a
// bucket is merely checked by its true distance.
#ifndef MASSSCENE_SPATIAL_HASH_H
#define MASSSCENE_SPATIAL_HASH_H

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#include "massscene/vec3.h"

namespace massscene {

namespace detail {

// Allocator asking Linux for transparent huge pages on large tables: a
// million points' random accesses otherwise pay a TLB miss on top of the
// cache miss, which is what made the cost per query grow with the count.
template <typename T>
struct HugePageAllocator {
    using value_type = T;
    HugePageAllocator() = default;
    template <typename U>
    HugePageAllocator(const HugePageAllocator<U>&) {}
    T* allocate(std::size_t n);
    void deallocate(T* p, std::size_t) { std::free(p); }
    template <typename U>
    bool operator==(const HugePageAllocator<U>&) const { return true; }
    template <typename U>
    bool operator!=(const HugePageAllocator<U>&) const { return false; }
};

void* allocate_maybe_huge(std::size_t bytes);

template <typename T>
T* HugePageAllocator<T>::allocate(std::size_t n) {
    return static_cast<T*>(allocate_maybe_huge(n * sizeof(T)));
}

}  // namespace detail

class SpatialHash {
  public:
    // min_distance 0 (no point is ever too close) or in [kLeastDistance, inf);
    // std::invalid_argument otherwise.
    explicit SpatialHash(double min_distance);

    // The least min_distance above 0: its square and inverse are still normal doubles.
    static constexpr double kLeastDistance = 1e-150;

    // True iff an inserted point lies strictly closer than min_distance
    // (a distance of exactly min_distance is allowed).
    bool has_point_within(const Vec3& p) const;

    void insert(const Vec3& p);

    // Room for n points without growing (a layout knows its count): saves
    // the rehashes and the tables' regrowth. At most kMaxPoints.
    void reserve(std::size_t n);

    std::size_t size() const { return count_; }

    // The most points a hash with min_distance > 0 holds: nodes are indexed with 32 bits.
    static constexpr std::size_t kMaxPoints = 0xffffffffu - 1;

    // Upper bound of the bytes per point of a hash with min_distance > 0: a
    // node, twice over for the vector's growth, and up to four 32-bit bucket
    // heads (the table doubles once it is half full).
    static constexpr double storage_per_point() { return 2.0 * sizeof(Node) + 4.0 * sizeof(std::uint32_t); }

  private:
    struct Cell {
        std::int64_t x, y, z;
    };
    struct Node {
        Vec3 point;
        std::uint32_t next;  // next node in the same bucket, or kEndOfChain
    };
    static constexpr std::uint32_t kEndOfChain = 0xffffffffu;

    Cell cell_of(const Vec3& p) const;
    std::int64_t cell_coordinate(double c) const;
    std::size_t bucket_of(std::int64_t x, std::int64_t y, std::int64_t z) const;
    bool chains_have_point_within(const Vec3& p, const std::uint32_t* first_nodes, int chains) const;
    void link(std::uint32_t node);
    void grow();

    double min_distance_;
    double min_distance_squared_;
    double cells_per_unit_ = 0;  // 1 / min_distance, rounded: cell_of() needs only to be monotone
    std::size_t count_ = 0;
    std::vector<Node, detail::HugePageAllocator<Node>> nodes_;
    std::vector<std::uint32_t, detail::HugePageAllocator<std::uint32_t>> bucket_head_;  // power-of-two size, at least twice the nodes
};

}  // namespace massscene

#endif  // MASSSCENE_SPATIAL_HASH_H
