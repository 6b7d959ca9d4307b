// Neighbour queries on a fixed set of points, for the SDL functions
// nearest(POINTS, P, K) and count_within(POINTS, P, R) (contract section 5).
//
// The answers are exactly those of a scan of the array: points are ordered
// by (squared distance to the query, index), so ties go to the lower index;
// "within R" is dot(p - q, p - q) <= R * R.
//
// Two structures, each built by the first query that needs it.
//
// The table of own points. Queries at the array's own points
// (nearest(P, P[I], 2), the soap bubble's question) are the common case: the
// first query with K <= kMaxTableK tabulates the K asked (and no more) for
// every point at once, kept in array order, so a loop over the array reads
// it in order; the element after the last one found is tried first, and a
// hash of the coordinates (built on the first miss) finds any other own
// point. A larger K asked later rebuilds it for that K. It is built on a grid
// of about 1.5 points a cell, the points sorted by cell, column by column:
// each cell's block of 3^3 cells is one gathered range, its points compute
// every distance to it in one vectorised loop and offer only those at or
// below the K-th smallest. Exact, ties included: the cells' geometry is
// taken from the points (see build_table_on_grid), and a point whose K-th
// distance is not below the distance to everything outside its block
// searches shells up to kMaxShell, then the tree. Points too clustered for
// the grid (too many in a cell even on a grid of 8 times the cells, as on a
// surface) are tabulated from the tree instead, leaf by leaf, once
// n / kTableAfter queries have gone unanswered.
//
// The tree, for every other query and count_within: a balanced KD-tree in
// arrays, the points sorted into the tree's order (each with its index in
// the array), split at the median of the widest axis down to leaves of at
// most 16 points; a node is a split value and an axis, its children are 2i+1
// and 2i+2, and a node's range of points follows from halving, so nothing
// else is stored. A leaf's points are neighbours in memory, on huge pages
// where Linux gives them: at a million points a query's cost is its cache
// misses.
//
// Measured (neighbour_index_bench.cpp, 1 000 000 points, CPU time on a
// shared machine: compare, do not quote): the grid table of K = 2 costs
// about 0.3 us a point (uniform in a cube; 0.4 on a sphere, on the finer
// grid), then 40-60 ns a query in array order; clustered points refused by
// the grid take about 1 us a point from the tree. A tree query costs 1-2 us,
// building the tree about 0.2 s. In the SDL loop (benchmarks/neighbours) the
// table and lookups cost 175-220 ns a call, against 700-730 ns for a whole
// loop iteration calling vlength(P[I]) and 980-1140 ns for the nearest
// call's own parsing and glue.
//
// Memory: 24 bytes a point for the points, 4 a tabulated K, 8 for the hash
// slots if built, and the tree's 33 if built; the grid's sort (about 50 bytes
// a point) only while the table is built.
//
// Cost: the grid table O(n) for points it takes; the tree O(n log n) to
// build, kth_nearest O(log n + K log K) expected, count_within O(log n + the
// count). The tree was chosen by measurement over nanoflann's KD-tree and a
// grid of buckets searched per query (neighbour_index_bench.cpp times them):
// that grid suits one density only and degrades on clusters, which is why the
// table's grid refuses clusters and checks its shells.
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

    void ensure_tree() const;  // builds the tree unless built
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
