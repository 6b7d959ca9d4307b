// Neighbour queries on a fixed set of points, for the SDL functions
// nearest(POINTS, P, K) and count_within(POINTS, P, R) (contract section 5).
//
// The answers are exactly those of a scan of the array: points are ordered
// by (squared distance to the query, index), so ties go to the lower index;
// "within R" is dot(p - q, p - q) <= R * R.
//
// The index is a balanced KD-tree in arrays: the points sorted into the
// tree's order (each with its index in the array), split at the median of
// the widest axis down to leaves of at most 16 points; a node is a split
// value and an axis, its children are 2i+1 and 2i+2, and a node's range of
// points follows from halving, so nothing else is stored. A leaf's points
// are neighbours in memory, and the points live on huge pages where Linux
// gives them: at a million points a query's cost is its cache misses.
//
// Queries at the array's own points (nearest(P, P[I], 2), the soap bubble's
// question) are the common case, and at a million points each costs a dozen
// cache misses in the tree. Once a query of K <= kTableK has been asked
// n / kTableAfter times, the index answers all of them for every point at
// once, leaf by leaf in tree order (each search starts in its own leaf, in
// cache), and keeps each point's kTableK nearest beside a copy of the point,
// in array order: a loop over the array reads the table in order, and any
// other own point is found by hashing its coordinates (two cache misses). A
// query elsewhere, or with a larger K, goes to the tree as before. The table
// costs 40 bytes a point and 8 of hash slots; building it takes about half
// a random query's time per point (neighbour_index_bench.cpp).
//
// Cost: building O(n log n); kth_nearest O(log n + K log K) expected;
// count_within O(log n + the count). Chosen by measurement over nanoflann's
// KD-tree and a grid of buckets like SpatialHash's: neighbour_index_bench.cpp
// times all three; the grid suits one density only and degrades on clusters.
#ifndef MASSSCENE_NEIGHBOUR_INDEX_H
#define MASSSCENE_NEIGHBOUR_INDEX_H

#include <cstddef>
#include <cstdint>
#include <vector>

#include "massscene/spatial_hash.h"
#include "massscene/vec3.h"

namespace massscene {

class NeighbourIndex {
  public:
    // Throws std::invalid_argument for a coordinate that is not finite, and
    // std::length_error for more than 2^32 - 1 points. An empty set is allowed
    // (size() == 0); the queries then throw std::invalid_argument.
    // Takes the points by value: a caller done with its vector moves it in.
    explicit NeighbourIndex(std::vector<Vec3> points);

    std::size_t size() const { return points_.size(); }

    // The 0-based index of the k-th nearest point to q (k = 1: the nearest).
    // Throws std::invalid_argument unless 1 <= k <= size() and q is finite.
    // Not thread-safe: it may build the tree or the table (see above).
    std::size_t kth_nearest(const Vec3& q, std::size_t k) const;

    // K up to which queries at the array's own points are tabulated.
    static constexpr std::size_t kMaxTableK = 4;
    // When the grid refuses the points, the table is built from the tree
    // once n / kTableAfter queries with K <= kMaxTableK have gone unanswered.
    static constexpr std::size_t kTableAfter = 16;
    bool has_table() const { return table_k_ > 0; }
    std::size_t table_k() const { return table_k_; }    // the K tabulated, 0 before the table
    bool grid_refused() const { return grid_refused_; }  // the points were too clustered for the grid
    bool has_tree() const { return tree_built_; }

    // The number of points p with dot(p - q, p - q) <= r * r. Throws
    // std::invalid_argument unless r >= 0 and q is finite.
    std::size_t count_within(const Vec3& q, double r) const;

    // Bytes the index holds per point, for planning: the points, a stored
    // point and index, at most 1/8 of a node (9 bytes), the table (4 bytes
    // per K) and its hash slots.
    static constexpr double storage_per_point() {
        return sizeof(Vec3) + sizeof(Stored) + 9.0 / 8.0 + 4.0 * kMaxTableK + 8.0;
    }

  private:
    struct Stored {
        Vec3 p;
        std::uint32_t index;  // in the array
    };
    static constexpr std::size_t kLeafSize = 16;
    static constexpr std::size_t kNotFound = ~std::size_t{0};
    // The grid's cells, shells and the clustering it refuses (see
    // build_table_on_grid).
    static constexpr double kPointsPerCell = 1.5;
    static constexpr int kMaxShell = 3;
    static constexpr double kMaxCellLoad = 16.0;
    static constexpr double kMaxCellsPerPoint = 8.0;

    void build_tree() const;
    void build(std::size_t node, std::size_t begin, std::size_t end, int level) const;
    // A subtree still to search: its node, points, depth, the offsets of q
    // from the splits that separate q from it, and their squared length.
    struct Frame {
        std::size_t node, begin, end;
        int level;
        Vec3 offset;
        double bound;
    };
    template <typename Visit>
    void search(const Vec3& q, Visit& visit) const { search_from(q, visit, {0, 0, stored_.size(), 0, Vec3(), 0.0}); }
    template <typename Visit>
    void search_from(const Vec3& q, Visit& visit, const Frame& start) const;
    void tabulate_leaves(std::size_t node, std::size_t begin, std::size_t end, int level, Frame* path,
                         std::size_t k) const;
    std::size_t tree_kth_nearest(const Vec3& q, std::size_t k) const;
    void build_table_on_grid(const Vec3& asked) const;
    void build_table_on_tree(const Vec3& asked) const;
    void table_done(std::size_t k, const Vec3& asked) const;
    void build_hash() const;
    std::size_t find_tabulated(const Vec3& q) const;  // the position of a point equal to q, or kNotFound

    std::vector<Vec3> points_;  // in array order

    // The tree, built on demand.
    mutable bool tree_built_ = false;
    mutable std::vector<Stored, detail::HugePageAllocator<Stored>> stored_;  // in tree order
    mutable std::vector<double> split_;                                       // per inner node
    mutable std::vector<std::uint8_t> axis_;                                  // per inner node: 0 x, 1 y, 2 z
    mutable int depth_ = 0;                                                   // every leaf is at this depth

    // The table of own points, built on demand: table_k_ nearest a point.
    mutable std::size_t most_asked_ = 0, table_k_ = 0, tree_table_queries_ = 0;
    mutable bool grid_refused_ = false;
    mutable std::vector<std::uint32_t, detail::HugePageAllocator<std::uint32_t>> table_nearest_;
    mutable std::vector<std::uint32_t, detail::HugePageAllocator<std::uint32_t>> slots_;  // hash, made on a miss
    mutable std::size_t last_found_ = 0;                                                  // in points_
};

// The same answers by a scan of every point: the definition, for tests.
std::size_t kth_nearest_by_scan(const std::vector<Vec3>& points, const Vec3& q, std::size_t k);
std::size_t count_within_by_scan(const std::vector<Vec3>& points, const Vec3& q, double r);

}  // namespace massscene

#endif  // MASSSCENE_NEIGHBOUR_INDEX_H
