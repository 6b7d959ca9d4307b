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

NeighbourIndex::NeighbourIndex(const std::vector<Vec3>& points) {
    if (points.size() > std::numeric_limits<std::uint32_t>::max())
        throw std::length_error("NeighbourIndex: more than 2^32 - 1 points");
    stored_.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!finite(points[i])) throw std::invalid_argument("NeighbourIndex: a coordinate is not finite");
        stored_.push_back({points[i], static_cast<std::uint32_t>(i)});
    }
    while ((stored_.size() >> depth_) > kLeafSize) ++depth_;
    if (depth_ > 0) {
        split_.resize((std::size_t{1} << depth_) - 1);
        axis_.resize(split_.size());
        build(0, 0, stored_.size(), 0);
    }
}

// Node `node` at depth `level` holds stored_[begin, end): split at the
// median of its widest axis, the lower half to the left child (2 node + 1).
void NeighbourIndex::build(std::size_t node, std::size_t begin, std::size_t end, int level) {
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
    if (k < 1 || k > stored_.size()) throw std::invalid_argument("NeighbourIndex: k outside 1..size()");
    if (!finite(q)) throw std::invalid_argument("NeighbourIndex: the query is not finite");
    if (k <= kTableK) {
        if (table_.empty() && ++small_k_queries_ >= stored_.size() / kTableAfter + 1) build_table();
        if (!table_.empty()) {
            const Tabulated* t = find_tabulated(q);
            if (t != nullptr) return t->nearest[k - 1];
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

}  // namespace

const NeighbourIndex::Tabulated* NeighbourIndex::find_tabulated(const Vec3& q) const {
    // An SDL loop asks for P[I], P[I + 1], ...: try the element after the
    // last one found before hashing. Any element equal to q has q's answers.
    const std::size_t next = last_found_ + 1;
    if (next < table_.size() && table_[next].p == q) return &table_[last_found_ = next];
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t s = hash_point(q) & mask;; s = (s + 1) & mask) {
        const std::uint32_t i = slots_[s];
        if (i == kEmptySlot) return nullptr;
        if (table_[i].p == q) return &table_[last_found_ = i];
    }
}

// Every stored point's kTableK nearest, searched in tree order (each search
// finds its leaves in cache) and kept in array order (a loop over the array
// reads the table in order); duplicates of a point share one hash slot.
void NeighbourIndex::build_table() const {
    const std::size_t n = stored_.size();
    const std::size_t k = std::min(kTableK, n);
    table_.resize(n);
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
            Tabulated& t = table_[stored_[j].index];
            t.p = stored_[j].p;
            for (std::size_t r = 0; r < k; ++r) t.nearest[r] = visit.best.at(r).index;
        }
    } else {
        Frame path[64];
        tabulate_leaves(0, 0, n, 0, path);
    }
    std::size_t slots = 1;
    while (slots < 2 * n) slots *= 2;
    slots_.assign(slots, kEmptySlot);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t s = hash_point(table_[i].p) & (slots - 1);; s = (s + 1) & (slots - 1)) {
            if (slots_[s] == kEmptySlot) {
                slots_[s] = static_cast<std::uint32_t>(i);
                break;
            }
            if (table_[slots_[s]].p == table_[i].p) break;
        }
    }
}

// The table's searches, leaf by leaf. A point's search starts with its own
// leaf, then walks up: at each ancestor the other child is searched only if
// q's squared offset from the ancestor's split does not exceed the K-th
// distance so far. That offset is the bound the top-down search gives that
// child (q lies inside every ancestor, so no other split separates them),
// and a subtree searched from there is pruned as search() prunes it: the
// answers are the top-down search's, ties included.
void NeighbourIndex::tabulate_leaves(std::size_t node, std::size_t begin, std::size_t end, int level,
                                     Frame* path) const {
    path[level] = {node, begin, end, level, Vec3(), 0.0};
    if (level < depth_) {
        const std::size_t mid = begin + (end - begin) / 2;
        tabulate_leaves(2 * node + 1, begin, mid, level + 1, path);
        tabulate_leaves(2 * node + 2, mid, end, level + 1, path);
        return;
    }
    const std::size_t k = std::min(kTableK, stored_.size());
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
        Tabulated& t = table_[stored_[j].index];
        t.p = q;
        for (std::size_t r = 0; r < k; ++r) t.nearest[r] = visit.best.at(r).index;
    }
}

std::size_t NeighbourIndex::tree_kth_nearest(const Vec3& q, std::size_t k) const {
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
    if (stored_.empty()) return 0;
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
