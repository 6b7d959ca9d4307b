// Minimum-distance test for layouts: expected constant work per query,
// however many points have been accepted.
//
// A uniform grid of cells of side 2 min_distance; a point closer than
// min_distance to the query lies in the 2x2x2 cells around it (more only
// where rounding widens the range). Cells hash to slots of one cache line
// each, holding the cell's first two points in place and a chain of the
// rest; the cells of one z column get consecutive slots. A query's cost is
// then its eight lines, fetched together, where cells of side min_distance
// with chains of nodes cost nine lines of heads and then a line per point
// (cachegrind, 673 593 points at 0.004 on a sphere: half the cache misses,
// two thirds of the instructions). No cell key is stored: a point of
// another cell met in a slot is merely checked by its true distance.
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

    // The most points a hash with min_distance > 0 holds: overflow nodes are indexed with 32 bits.
    static constexpr std::size_t kMaxPoints = 0xffffffffu - 1;

    // Upper bound of the bytes per point of a hash with min_distance > 0: a
    // slot for every point at most (the table doubles once it holds two
    // points a slot), and an overflow node, twice over for the vector's growth.
    static constexpr double storage_per_point() { return sizeof(Slot) + 2.0 * sizeof(Node); }

  private:
    struct Cell {
        std::int64_t x, y, z;
    };
    static constexpr int kPointsInSlot = 2;
    struct alignas(64) Slot {
        Vec3 point[kPointsInSlot];
        std::uint32_t held = 0;           // of point[]
        std::uint32_t overflow = 0xffffffffu;  // first node of the rest, or kEndOfChain
    };
    struct Node {
        Vec3 point;
        std::uint32_t next;  // next node of the same slot, or kEndOfChain
    };
    static constexpr std::uint32_t kEndOfChain = 0xffffffffu;

    Cell cell_of(const Vec3& p) const;
    std::int64_t cell_coordinate(double c) const;
    std::size_t slot_of(std::int64_t x, std::int64_t y, std::int64_t z) const;
    void place(const Vec3& p);
    void rehash(std::size_t slots);

    double min_distance_;
    double min_distance_squared_;
    double cells_per_unit_ = 0;  // 1 / (2 min_distance), rounded: cell_of() needs only to be monotone
    std::size_t count_ = 0;
    std::vector<Slot, detail::HugePageAllocator<Slot>> slots_;  // power-of-two size, at least half the points
    std::vector<Node, detail::HugePageAllocator<Node>> overflow_;
};

}  // namespace massscene

#endif  // MASSSCENE_SPATIAL_HASH_H
