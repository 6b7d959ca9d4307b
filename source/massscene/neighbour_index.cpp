#include "massscene/neighbour_index.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>

namespace massscene {

namespace {

// Points a leaf holds at most. neighbour_index_bench, 1 000 000 points,
// ns per query (cube / sphere / clumps): 4: 2400 1578 2121; 8: 1796 1321
// 1933; 16: 1736 1198 1677 (a loaded machine: compare, do not quote).
constexpr std::size_t kLeafSize = 16;

double distance_squared(const Vec3& a, const Vec3& b) {
    const Vec3 d = a - b;
    return dot(d, d);
}

bool finite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

double coordinate(const Vec3& p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }

// A candidate ranked as the scan ranks it.
struct Ranked {
    double d2;
    std::uint32_t index;
    bool operator<(const Ranked& o) const { return d2 < o.d2 || (d2 == o.d2 && index < o.index); }
};

// The k best candidates met so far. Up to kSorted of them in a sorted array
// (a K of 2 to 4 is the common query: insertion beats a heap there), more
// in a max-heap; either way the worst of them is worst().
class KBest {
  public:
    explicit KBest(std::size_t k) : k_(k) {
        if (k > kSorted) spill_.resize(k);
        best_ = k > kSorted ? spill_.data() : inline_;
    }
    KBest(const KBest&) = delete;  // best_ may point into the object itself
    // The distance a point must not exceed to enter: infinity until k are in.
    double bound() const { return bound_; }
    void offer(const Ranked& r) {
        if (size_ == k_ && !(r < worst())) return;
        if (k_ <= kSorted) {
            std::size_t i = size_ < k_ ? size_++ : size_ - 1;
            for (; i > 0 && r < best_[i - 1]; --i) best_[i] = best_[i - 1];
            best_[i] = r;
        } else if (size_ < k_) {
            best_[size_++] = r;
            std::push_heap(best_, best_ + size_);
        } else {
            std::pop_heap(best_, best_ + size_);
            best_[size_ - 1] = r;
            std::push_heap(best_, best_ + size_);
        }
        if (size_ == k_) bound_ = worst().d2;
    }
    const Ranked& worst() const { return k_ <= kSorted ? best_[size_ - 1] : best_[0]; }
    // The r-th best (0-based); sorts a heap first.
    const Ranked& at(std::size_t r) {
        if (k_ > kSorted && !sorted_) {
            std::sort_heap(best_, best_ + size_);
            sorted_ = true;
        }
        return best_[r];
    }

  private:
    static constexpr std::size_t kSorted = 16;
    std::size_t k_, size_ = 0;
    double bound_ = std::numeric_limits<double>::infinity();
    bool sorted_ = false;
    Ranked inline_[kSorted];
    std::vector<Ranked> spill_;
    Ranked* best_;
};

}  // namespace

NeighbourIndex::NeighbourIndex(std::vector<Vec3> points) : points_(std::move(points)) {
    if (points_.size() > std::numeric_limits<std::uint32_t>::max())
        throw std::length_error("NeighbourIndex: more than 2^32 - 1 points");
    for (const Vec3& p : points_)
        if (!finite(p)) throw std::invalid_argument("NeighbourIndex: a coordinate is not finite");
}

// The tree, built by the first query that needs it.
void NeighbourIndex::ensure_tree() const {
    if (tree_built_) return;
    tree_built_ = true;
    stored_.resize(points_.size());
    for (std::size_t i = 0; i < points_.size(); ++i) stored_[i] = {points_[i], static_cast<std::uint32_t>(i)};
    while ((stored_.size() >> depth_) > kLeafSize) ++depth_;
    if (depth_ > 0) {
        split_.resize((std::size_t{1} << depth_) - 1);
        axis_.resize(split_.size());
        build(0, 0, stored_.size(), 0);
    }
}

// Node `node` at depth `level` holds stored_[begin, end): split at the
// median of its widest axis, the lower half to the left child (2 node + 1).
void NeighbourIndex::build(std::size_t node, std::size_t begin, std::size_t end, int level) const {
    if (level == depth_) return;
    Vec3 lo = stored_[begin].p, hi = lo;
    for (std::size_t i = begin; i < end; ++i) {
        const Vec3& p = stored_[i].p;
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    const Vec3 e = hi - lo;
    const int axis = e.x >= e.y && e.x >= e.z ? 0 : e.y >= e.z ? 1 : 2;
    const std::size_t mid = begin + (end - begin) / 2;
    std::nth_element(stored_.begin() + static_cast<std::ptrdiff_t>(begin),
                     stored_.begin() + static_cast<std::ptrdiff_t>(mid),
                     stored_.begin() + static_cast<std::ptrdiff_t>(end), [axis](const Stored& a, const Stored& b) {
                         return coordinate(a.p, axis) < coordinate(b.p, axis);
                     });
    split_[node] = coordinate(stored_[mid].p, axis);
    axis_[node] = static_cast<std::uint8_t>(axis);
    build(2 * node + 1, begin, mid, level + 1);
    build(2 * node + 2, mid, end, level + 1);
}

// The search visits the child holding q first, then the other one unless
// its lower bound exceeds the current K-th distance. The bound is the sum of
// the squared offsets of q from the splits crossed, per axis, summed in the
// order x, y, z as dot() sums: rounding is monotone, so the bound computed
// never exceeds the distance computed to any point beyond those splits, and
// pruning on "bound > K-th distance" is exact, ties included.
template <typename Visit>
void NeighbourIndex::search_from(const Vec3& q, Visit& visit, const Frame& start) const {
    Frame stack[64 * 2];
    int top = 0;
    stack[top++] = start;
    while (top > 0) {
        const Frame f = stack[--top];
        if (f.bound > visit.bound()) continue;
        if (f.level == depth_) {
            for (std::size_t i = f.begin; i < f.end; ++i) visit.leaf_point(stored_[i]);
            continue;
        }
        const int axis = axis_[f.node];
        const double diff = coordinate(q, axis) - split_[f.node];
        const std::size_t mid = f.begin + (f.end - f.begin) / 2;
        Frame near{2 * f.node + 1, f.begin, mid, f.level + 1, f.offset, f.bound};
        Frame far{2 * f.node + 2, mid, f.end, f.level + 1, f.offset, 0.0};
        if (diff > 0) {
            std::swap(near.node, far.node);
            std::swap(near.begin, far.begin);
            std::swap(near.end, far.end);
        }
        (axis == 0 ? far.offset.x : axis == 1 ? far.offset.y : far.offset.z) = diff;
        far.bound = dot(far.offset, far.offset);
        stack[top++] = far;  // the near child is popped first
        stack[top++] = near;
    }
}

std::size_t NeighbourIndex::kth_nearest(const Vec3& q, std::size_t k) const {
    if (k < 1 || k > points_.size()) throw std::invalid_argument("NeighbourIndex: k outside 1..size()");
    if (!finite(q)) throw std::invalid_argument("NeighbourIndex: the query is not finite");
    if (k <= kMaxTableK) {
        if (k > table_k_) {
            most_asked_ = std::max(most_asked_, k);
            if (!grid_refused_)
                build_table_on_grid(q);
            else if (++tree_table_queries_ > points_.size() / kTableAfter)
                build_table_on_tree(q);
        }
        if (k <= table_k_) {
            const std::size_t at = find_tabulated(q);
            if (at != kNotFound) return table_nearest_[at * table_k_ + k - 1];
        }
    }
    return tree_kth_nearest(q, k);
}

namespace {

constexpr std::uint32_t kEmptySlot = 0xffffffffu;

std::uint64_t bits_of(double v) {
    if (v == 0) v = 0;  // -0 and 0 are one point
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

std::uint64_t hash_point(const Vec3& p) {
    std::uint64_t h = bits_of(p.x) * 0x9e3779b97f4a7c15ULL;
    h = (h ^ (h >> 31) ^ bits_of(p.y)) * 0xbf58476d1ce4e5b9ULL;
    h = (h ^ (h >> 29) ^ bits_of(p.z)) * 0x94d049bb133111ebULL;
    return h ^ (h >> 32);
}

// The table's few best of one point, sorted, k = last + 1 <= kMaxTableK;
// distances and indices apart, so that shifting them moves plain words.
struct FewBest {
    double d2[NeighbourIndex::kMaxTableK];
    std::uint32_t index[NeighbourIndex::kMaxTableK];
    std::uint32_t last = 0, size = 0;
    double bound = std::numeric_limits<double>::infinity();
    void offer(double d, std::uint32_t i) {
        std::uint32_t at;
        if (size > last) {
            if (d > bound || (d == bound && i > index[last])) return;
            at = last;
        } else {
            at = size++;
        }
        for (; at > 0 && (d < d2[at - 1] || (d == d2[at - 1] && i < index[at - 1])); --at) {
            d2[at] = d2[at - 1];
            index[at] = index[at - 1];
        }
        d2[at] = d;
        index[at] = i;
        if (size > last) bound = d2[last];
    }
};

double gap(double q, double lo, double hi) { return q < lo ? lo - q : q > hi ? q - hi : 0.0; }

// The K-th smallest of d[0..m), counting repeats; infinity if m < K. Four
// lanes each keep their K smallest with min and max only (no branches, no
// chain of dependent steps as long as one lane's), then merge. Distances are
// never NaN (sums of squares), so min and max are exact.
template <int K>
double kth_smallest_of(const double* d, std::size_t m) {
    constexpr int kLanes = 4;
    const double inf = std::numeric_limits<double>::infinity();
    double v[kLanes][K];
    for (auto& lane : v)
        for (double& x : lane) x = inf;
    const auto insert = [](double* lane, double x) {
        for (int r = K - 1; r > 0; --r) lane[r] = std::min(lane[r], std::max(lane[r - 1], x));
        lane[0] = std::min(lane[0], x);
    };
    std::size_t i = 0;
    for (; i + kLanes <= m; i += kLanes)
        for (int l = 0; l < kLanes; ++l) insert(v[l], d[i + l]);
    for (; i < m; ++i) insert(v[0], d[i]);
    for (int l = 1; l < kLanes; ++l)
        for (int r = 0; r < K; ++r) insert(v[0], v[l][r]);
    return v[0][K - 1];
}

double kth_smallest(const double* d, std::size_t m, std::size_t k) {
    switch (k) {
        case 1: return kth_smallest_of<1>(d, m);
        case 2: return kth_smallest_of<2>(d, m);
        case 3: return kth_smallest_of<3>(d, m);
        default: return kth_smallest_of<4>(d, m);
    }
}

}  // namespace

std::size_t NeighbourIndex::find_tabulated(const Vec3& q) const {
    // An SDL loop asks for P[I], P[I + 1], ..., maybe more than once each:
    // try the element after the last one found, and that one, before
    // hashing. Any element equal to q has q's answers.
    const std::size_t next = last_found_ + 1;
    if (next < points_.size() && points_[next] == q) return last_found_ = next;
    if (points_[last_found_] == q) return last_found_;
    if (slots_.empty()) build_hash();
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t s = hash_point(q) & mask;; s = (s + 1) & mask) {
        const std::uint32_t i = slots_[s];
        if (i == kEmptySlot) return kNotFound;
        if (points_[i] == q) return last_found_ = i;
    }
}

// Duplicates of a point share one slot.
void NeighbourIndex::build_hash() const {
    const std::size_t n = points_.size();
    std::size_t slots = 1;
    while (slots < 2 * n) slots *= 2;
    slots_.assign(slots, kEmptySlot);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t s = hash_point(points_[i]) & (slots - 1);; s = (s + 1) & (slots - 1)) {
            if (slots_[s] == kEmptySlot) {
                slots_[s] = static_cast<std::uint32_t>(i);
                break;
            }
            if (points_[slots_[s]] == points_[i]) break;
        }
    }
}

// The query that asked for the table is likely P[I] of a loop: find it once
// by a scan, so that the loop's next query hits without a hash.
void NeighbourIndex::table_done(std::size_t k, const Vec3& asked) const {
    table_k_ = k;
    tree_table_queries_ = 0;
    last_found_ = 0;
    for (std::size_t i = 0; i < points_.size(); ++i)
        if (points_[i] == asked) {
            last_found_ = i;
            break;
        }
}

// Every point's most_asked_ nearest, searched in tree order (each search
// finds its leaves in cache) and kept in array order (a loop over the array
// reads the table in order).
void NeighbourIndex::build_table_on_tree(const Vec3& asked) const {
    ensure_tree();
    const std::size_t n = stored_.size();
    const std::size_t k = std::min(most_asked_, n);
    table_k_ = 0;
    table_nearest_.resize(n * k);
    struct Visit {
        const Vec3& q;
        KBest best;
        double bound() const { return best.bound(); }
        void leaf_point(const Stored& s) { best.offer({distance_squared(s.p, q), s.index}); }
    };
    if (depth_ == 0) {
        for (std::size_t j = 0; j < n; ++j) {
            Visit visit{stored_[j].p, KBest(k)};
            search(stored_[j].p, visit);
            for (std::size_t r = 0; r < k; ++r)
                table_nearest_[std::size_t{stored_[j].index} * k + r] = visit.best.at(r).index;
        }
    } else {
        Frame path[64];
        tabulate_leaves(0, 0, n, 0, path, k);
    }
    table_done(k, asked);
}

// Every point's most_asked_ nearest on a grid of about kPointsPerCell points
// a cell, cell by cell. Exact because the geometry comes from the points,
// not from the nominal cells: a point's cell on each axis is a monotone
// function of its coordinate, so the points of slab i of an axis lie between
// the smallest and largest coordinate seen in it, slabs do not overlap, and
// the distance computed to any point of a cell is at least the gap computed
// from q to that cell's box of slab ranges, the squares summed in dot()'s
// order (see box bounds in search_from); and every point outside the block
// of cells searched is at least as far as the nearest slab range beyond it
// on some axis. A point is done when its K-th distance is below that: a
// point of equal distance could still win the tie by index. Shells grow up
// to kMaxShell; a point not done by then (a sparse spot) asks the tree.
// Clustered points (the sum of squared cell counts above kMaxCellLoad n)
// make the grid slow: it refuses them, and the tree's table serves.
void NeighbourIndex::build_table_on_grid(const Vec3& asked) const {
    const std::size_t n = points_.size();
    const std::size_t k = std::min(most_asked_, n);
    Vec3 lo = points_[0], hi = lo;
    for (const Vec3& p : points_) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    // Cells: cubes of side h over the box, the thin axes of flat sets one
    // cell thick. In halves, so that no extent of finite points overflows.
    const Vec3 half_lo = lo * 0.5, e = hi * 0.5 - half_lo;
    const double widest = std::max({e.x, e.y, e.z});
    // Points on a surface crowd a grid sized for a volume: a grid of 8
    // times the cells is tried (up to kMaxCellsPerPoint) before refusing.
    const double ext[3] = {e.x, e.y, e.z}, base[3] = {half_lo.x, half_lo.y, half_lo.z};
    const double inf = std::numeric_limits<double>::infinity();
    int dims[3] = {1, 1, 1};
    std::vector<std::uint32_t> cell_of(n), start;
    std::vector<double> slab_lo[3], slab_hi[3];
    std::size_t cells = 1;
    for (double cells_wanted = std::max(1.0, static_cast<double>(n) / kPointsPerCell);; cells_wanted *= 8) {
        if (widest > 0) {
            const double floor_extent = widest * 1e-6;
            const double volume =
                std::max(e.x, floor_extent) * std::max(e.y, floor_extent) * std::max(e.z, floor_extent);
            for (double h = std::cbrt(volume / cells_wanted);; h *= 1.25) {
                double total = 1;
                for (int a = 0; a < 3; ++a) {
                    dims[a] = static_cast<int>(std::min(1e6, std::max(1.0, std::ceil(ext[a] / h))));
                    total *= dims[a];
                }
                if (total <= cells_wanted * 1.5 + 1) break;
            }
        }
        // Any monotone map of the coordinate will do: the slabs' ranges are
        // what the points in them span.
        double scale[3], last[3];
        for (int a = 0; a < 3; ++a) scale[a] = dims[a] == 1 ? 0.0 : dims[a] / ext[a], last[a] = dims[a] - 1;
        const auto slab_of = [&](const Vec3& p, int a) {
            const double v = (a == 0 ? p.x : a == 1 ? p.y : p.z) * 0.5 - base[a];
            return static_cast<int>(std::min(last[a], v * scale[a]));
        };
        cells = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
        start.assign(cells + 1, 0);
        for (int a = 0; a < 3; ++a) slab_lo[a].assign(dims[a], inf), slab_hi[a].assign(dims[a], -inf);
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3& p = points_[i];
            const int c[3] = {slab_of(p, 0), slab_of(p, 1), slab_of(p, 2)};
            const double v[3] = {p.x, p.y, p.z};
            for (int a = 0; a < 3; ++a) {
                slab_lo[a][c[a]] = std::min(slab_lo[a][c[a]], v[a]);
                slab_hi[a][c[a]] = std::max(slab_hi[a][c[a]], v[a]);
            }
            cell_of[i] = static_cast<std::uint32_t>((static_cast<std::size_t>(c[0]) * dims[1] + c[1]) * dims[2] + c[2]);
            ++start[cell_of[i] + 1];
        }
        double load = 0;
        for (std::size_t c = 1; c <= cells; ++c) load += static_cast<double>(start[c]) * start[c];
        if (load <= kMaxCellLoad * static_cast<double>(n)) break;
        if (widest == 0 || cells_wanted * 8 > kMaxCellsPerPoint * static_cast<double>(n) ||
            cells_wanted * 8 * 1.5 > 4e9) {
            grid_refused_ = true;
            return;
        }
    }
    for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
    std::vector<Stored> sorted(n);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < n; ++i) sorted[fill[cell_of[i]]++] = {points_[i], static_cast<std::uint32_t>(i)};
    }
    // below[a][m]: the largest coordinate in slabs < m; above[a][m]: the
    // smallest in slabs > m; +-inf where there are none.
    std::vector<double> below[3], above[3];
    for (int a = 0; a < 3; ++a) {
        below[a].assign(dims[a] + 1, -inf);
        above[a].assign(dims[a] + 1, inf);
        for (int m = 1; m <= dims[a]; ++m) below[a][m] = std::max(below[a][m - 1], slab_hi[a][m - 1]);
        for (int m = dims[a] - 1; m > 0; --m) above[a][m - 1] = std::min(above[a][m], slab_lo[a][m]);
    }
    table_k_ = 0;
    table_nearest_.resize(n * k);
    // Shells 2 to kMaxShell around cell c for a point q whose block of 3^3
    // cells did not settle it; false if these do not either.
    const auto search_shells = [&](const Vec3& q, const int c[3], FewBest& best) {
        const double qv[3] = {q.x, q.y, q.z};
        for (int s = 2; s <= kMaxShell; ++s) {
            double g2[3][2 * kMaxShell + 1];  // squared gaps from q to the block's slabs
            int from[3], to[3];
            for (int a = 0; a < 3; ++a) {
                from[a] = std::max(0, c[a] - s) - c[a];
                to[a] = std::min(dims[a] - 1, c[a] + s) - c[a];
                for (int d = from[a]; d <= to[a]; ++d) {
                    const double g = gap(qv[a], slab_lo[a][c[a] + d], slab_hi[a][c[a] + d]);
                    g2[a][d + kMaxShell] = g * g;
                }
            }
            for (int dx = from[0]; dx <= to[0]; ++dx)
                for (int dy = from[1]; dy <= to[1]; ++dy) {
                    const bool edge = dx == -s || dx == s || dy == -s || dy == s;
                    for (int dz = from[2]; dz <= to[2]; ++dz) {
                        if (!edge && dz != -s && dz != s) continue;  // searched in an inner shell
                        const double bound = g2[0][dx + kMaxShell] + g2[1][dy + kMaxShell] + g2[2][dz + kMaxShell];
                        if (bound > best.bound) continue;
                        const std::size_t other =
                            (static_cast<std::size_t>(c[0] + dx) * dims[1] + (c[1] + dy)) * dims[2] + (c[2] + dz);
                        for (std::uint32_t i = start[other]; i < start[other + 1]; ++i)
                            best.offer(distance_squared(sorted[i].p, q), sorted[i].index);
                    }
                }
            double outside = inf;
            for (int a = 0; a < 3; ++a) {
                const double low = qv[a] - below[a][c[a] + from[a]];
                const double high = above[a][c[a] + to[a]] - qv[a];
                outside = std::min({outside, low * low, high * high});
            }
            if (best.size > best.last && best.bound < outside) return true;
        }
        return false;
    };
    // Column by column along z: the points of the 3 x 3 rows around it are
    // gathered once, coordinates apart, slab by slab in z, so that a cell's
    // block of 3^3 cells is one range of the gathered points. Each point of
    // the cell computes every distance to it in one loop the compiler
    // vectorises (in dot()'s order), then keeps its few best.
    std::vector<double> bx, by, bz, bd;
    std::vector<std::uint32_t> bi, bh, unresolved, by_cell(n * k), zstart(dims[2] + 1);
    for (int cx = 0; cx < dims[0]; ++cx)
        for (int cy = 0; cy < dims[1]; ++cy) {
            const std::size_t column = (static_cast<std::size_t>(cx) * dims[1] + cy) * dims[2];
            if (start[column] == start[column + dims[2]]) continue;
            const int x0 = std::max(0, cx - 1), x1 = std::min(dims[0] - 1, cx + 1);
            const int y0 = std::max(0, cy - 1), y1 = std::min(dims[1] - 1, cy + 1);
            std::size_t total = 0;
            for (int x = x0; x <= x1; ++x)
                for (int y = y0; y <= y1; ++y) {
                    const std::size_t row = (static_cast<std::size_t>(x) * dims[1] + y) * dims[2];
                    total += start[row + dims[2]] - start[row];
                }
            if (bx.size() < total)
                bx.resize(total), by.resize(total), bz.resize(total), bd.resize(total), bi.resize(total),
                    bh.resize(total + 1);
            std::size_t filled = 0;
            for (int z = 0; z < dims[2]; ++z) {
                zstart[z] = static_cast<std::uint32_t>(filled);
                for (int x = x0; x <= x1; ++x)
                    for (int y = y0; y <= y1; ++y) {
                        const std::size_t at = (static_cast<std::size_t>(x) * dims[1] + y) * dims[2] + z;
                        for (std::uint32_t i = start[at]; i < start[at + 1]; ++i, ++filled) {
                            bx[filled] = sorted[i].p.x;
                            by[filled] = sorted[i].p.y;
                            bz[filled] = sorted[i].p.z;
                            bi[filled] = sorted[i].index;
                        }
                    }
            }
            zstart[dims[2]] = static_cast<std::uint32_t>(filled);
            for (int cz = 0; cz < dims[2]; ++cz) {
                const std::size_t cell = column + cz;
                if (start[cell] == start[cell + 1]) continue;
                const int c[3] = {cx, cy, cz};
                const int from[3] = {x0, y0, std::max(0, cz - 1)}, to[3] = {x1, y1, std::min(dims[2] - 1, cz + 1)};
                const std::size_t block = zstart[from[2]], m = zstart[to[2] + 1] - block;
                // Beyond the block, per axis and side: the nearest coordinate.
                const double low[3] = {below[0][from[0]], below[1][from[1]], below[2][from[2]]};
                const double high[3] = {above[0][to[0]], above[1][to[1]], above[2][to[2]]};
                for (std::uint32_t j = start[cell]; j < start[cell + 1]; ++j) {
                    const Vec3 q = sorted[j].p;
                    const double* const px = bx.data() + block;
                    const double* const py = by.data() + block;
                    const double* const pz = bz.data() + block;
                    const std::uint32_t* const pi = bi.data() + block;
                    double* const d2 = bd.data();
                    for (std::size_t i = 0; i < m; ++i) {
                        const double dx = px[i] - q.x, dy = py[i] - q.y, dz = pz[i] - q.z;
                        d2[i] = dx * dx + dy * dy + dz * dz;
                    }
                    FewBest best;
                    best.last = static_cast<std::uint32_t>(k - 1);
                    // Only the points at or below the K-th smallest
                    // distance can be among the K best: offer those.
                    const double kth = kth_smallest(d2, m, k);
                    // Which those are, without a branch a point (it would
                    // mispredict at each of them): the positions packed
                    // into `hit`, then offered.
                    std::uint32_t* const hit = bh.data();
                    std::size_t hits = 0;
                    for (std::size_t i = 0; i < m; ++i) {
                        hit[hits] = static_cast<std::uint32_t>(i);
                        hits += d2[i] <= kth;
                    }
                    for (std::size_t h = 0; h < hits; ++h) best.offer(d2[hit[h]], pi[hit[h]]);
                    const double qv[3] = {q.x, q.y, q.z};
                    double outside = inf;
                    for (int a = 0; a < 3; ++a) {
                        const double below_gap = qv[a] - low[a], above_gap = high[a] - qv[a];
                        outside = std::min({outside, below_gap * below_gap, above_gap * above_gap});
                    }
                    if (!(best.size > best.last && best.bound < outside) && !search_shells(q, c, best)) {
                        unresolved.push_back(sorted[j].index);
                        continue;
                    }
                    for (std::size_t r = 0; r < k; ++r) by_cell[std::size_t{j} * k + r] = best.index[r];
                }
            }
        }
    // Into array order in one pass: scattered writes amid the searches
    // cost more.
    for (std::size_t j = 0; j < n; ++j)
        for (std::size_t r = 0; r < k; ++r) table_nearest_[std::size_t{sorted[j].index} * k + r] = by_cell[j * k + r];
    for (const std::uint32_t index : unresolved)
        for (std::size_t r = 0; r < k; ++r) table_nearest_[std::size_t{index} * k + r] = tree_kth_nearest(points_[index], r + 1);
    table_done(k, asked);
}

// The table's searches, leaf by leaf. A point's search starts with its own
// leaf, then walks up: at each ancestor the other child is searched only if
// q's squared offset from the ancestor's split does not exceed the K-th
// distance so far. That offset is the bound the top-down search gives that
// child (q lies inside every ancestor, so no other split separates them),
// and a subtree searched from there is pruned as search() prunes it: the
// answers are the top-down search's, ties included.
void NeighbourIndex::tabulate_leaves(std::size_t node, std::size_t begin, std::size_t end, int level,
                                     Frame* path, std::size_t k) const {
    path[level] = {node, begin, end, level, Vec3(), 0.0};
    if (level < depth_) {
        const std::size_t mid = begin + (end - begin) / 2;
        tabulate_leaves(2 * node + 1, begin, mid, level + 1, path, k);
        tabulate_leaves(2 * node + 2, mid, end, level + 1, path, k);
        return;
    }
    struct Visit {
        const Vec3& q;
        KBest best;
        double bound() const { return best.bound(); }
        void leaf_point(const Stored& s) { best.offer({distance_squared(s.p, q), s.index}); }
    };
    for (std::size_t j = begin; j < end; ++j) {
        const Vec3& q = stored_[j].p;
        Visit visit{q, KBest(k)};
        for (std::size_t i = begin; i < end; ++i) visit.leaf_point(stored_[i]);
        for (int up = depth_ - 1; up >= 0; --up) {
            const Frame& a = path[up];
            const Frame& child = path[up + 1];
            const int axis = axis_[a.node];
            const double diff = coordinate(q, axis) - split_[a.node];
            Vec3 offset;
            (axis == 0 ? offset.x : axis == 1 ? offset.y : offset.z) = diff;
            const double bound = dot(offset, offset);
            if (bound > visit.bound()) continue;
            const std::size_t mid = a.begin + (a.end - a.begin) / 2;
            const bool child_is_left = child.node == 2 * a.node + 1;
            const Frame sibling = child_is_left ? Frame{2 * a.node + 2, mid, a.end, up + 1, offset, bound}
                                                : Frame{2 * a.node + 1, a.begin, mid, up + 1, offset, bound};
            search_from(q, visit, sibling);
        }
        for (std::size_t r = 0; r < k; ++r)
            table_nearest_[std::size_t{stored_[j].index} * k + r] = visit.best.at(r).index;
    }
}

std::size_t NeighbourIndex::tree_kth_nearest(const Vec3& q, std::size_t k) const {
    ensure_tree();
    struct Visit {
        const Vec3& q;
        KBest best;
        double bound() const { return best.bound(); }
        void leaf_point(const Stored& s) { best.offer({distance_squared(s.p, q), s.index}); }
    } visit{q, KBest(k)};
    search(q, visit);
    return visit.best.worst().index;
}

std::size_t NeighbourIndex::count_within(const Vec3& q, double r) const {
    if (!(r >= 0)) throw std::invalid_argument("NeighbourIndex: r must be >= 0");
    if (!finite(q)) throw std::invalid_argument("NeighbourIndex: the query is not finite");
    struct Visit {
        const Vec3& q;
        double r2;
        std::size_t count;
        double bound() const { return r2; }
        void leaf_point(const Stored& s) { count += distance_squared(s.p, q) <= r2; }
    } visit{q, r * r, 0};
    if (points_.empty()) return 0;
    ensure_tree();
    search(q, visit);
    return visit.count;
}

std::size_t kth_nearest_by_scan(const std::vector<Vec3>& points, const Vec3& q, std::size_t k) {
    if (k < 1 || k > points.size()) throw std::invalid_argument("kth_nearest_by_scan: k outside 1..size()");
    std::vector<Ranked> all(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        all[i] = {distance_squared(points[i], q), static_cast<std::uint32_t>(i)};
    std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k - 1), all.end());
    return all[k - 1].index;
}

std::size_t count_within_by_scan(const std::vector<Vec3>& points, const Vec3& q, double r) {
    if (!(r >= 0)) throw std::invalid_argument("count_within_by_scan: r must be >= 0");
    const double r2 = r * r;
    std::size_t n = 0;
    for (const Vec3& p : points) n += distance_squared(p, q) <= r2;
    return n;
}

}  // namespace massscene
