#include "massscene/spatial_hash.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace massscene {

namespace {

// Cell coordinates are clamped here; clamping is monotone and never widens a
// gap, so neighbours stay neighbours (only far-out points share buckets).
constexpr double kCellLimit = 4.0e18;

std::uint64_t mix(std::uint64_t h) {
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ULL;
    return h ^ (h >> 33);
}

}  // namespace

namespace detail {

void* allocate_maybe_huge(std::size_t bytes) {
    constexpr std::size_t kHugePage = std::size_t{2} << 20;
    if (bytes < kHugePage) {
        if (void* p = std::malloc(bytes == 0 ? 1 : bytes)) return p;
        throw std::bad_alloc();
    }
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE);  // a hint; failure only costs speed
#endif
    return p;
}

}  // namespace detail

SpatialHash::SpatialHash(double min_distance)
    : min_distance_(min_distance), min_distance_squared_(min_distance * min_distance) {
    if (!(min_distance >= 0) || !std::isfinite(min_distance))
        throw std::invalid_argument("SpatialHash: min_distance must be finite and >= 0");
    if (min_distance > 0 && min_distance < kLeastDistance)
        throw std::invalid_argument("SpatialHash: min_distance too small to be told from 0");
    if (min_distance_ > 0) {
        bucket_head_.assign(1024, kEndOfChain);
        cells_per_unit_ = 1 / min_distance_;
    }
}

std::int64_t SpatialHash::cell_coordinate(double c) const {
    // A product, not a quotient: cells of side about min_distance, and any
    // nondecreasing map keeps the query's cell range exact (see has_point_within).
    const double cell = std::floor(c * cells_per_unit_);
    if (!(cell > -kCellLimit)) return static_cast<std::int64_t>(-kCellLimit);
    if (!(cell < kCellLimit)) return static_cast<std::int64_t>(kCellLimit);
    return static_cast<std::int64_t>(cell);
}

SpatialHash::Cell SpatialHash::cell_of(const Vec3& p) const {
    return {cell_coordinate(p.x), cell_coordinate(p.y), cell_coordinate(p.z)};
}

std::size_t SpatialHash::bucket_of(std::int64_t x, std::int64_t y, std::int64_t z) const {
    const std::uint64_t column = mix(static_cast<std::uint64_t>(x) * 0x9e3779b97f4a7c15ULL ^
                                     mix(static_cast<std::uint64_t>(y)));
    return static_cast<std::size_t>((column + static_cast<std::uint64_t>(z)) & (bucket_head_.size() - 1));
}

bool SpatialHash::has_point_within(const Vec3& p) const {
    if (min_distance_ == 0 || count_ == 0) return false;
    // The cell range of [p - D, p + D] rather than cell(p) +- 1: with huge
    // coordinates rounding may put a close point two cells away, and this
    // range is still exact because rounding, the product and floor are all
    // nondecreasing: a coordinate within D of p's lies in it.
    const Cell lo = cell_of(p - Vec3(min_distance_, min_distance_, min_distance_));
    const Cell hi = cell_of(p + Vec3(min_distance_, min_distance_, min_distance_));

    // Memory is touched in stages, each prefetched as a batch, so that the
    // cache misses of the (usually 27) cells overlap instead of queueing:
    // bucket heads of a batch of columns first, then the first nodes.
    constexpr int kBatchColumns = 9, kMaxColumnCells = 8;
    std::size_t column_bucket[kBatchColumns];
    std::uint32_t first_nodes[kBatchColumns * kMaxColumnCells];
    int columns = 0;
    const std::int64_t column_cells = hi.z - lo.z + 1;
    const auto batch_has_point_within = [&]() {
        int chains = 0;
        for (int c = 0; c < columns; ++c) {
            for (std::int64_t k = 0; k < column_cells; ++k) {
                const std::uint32_t node =
                    bucket_head_[(column_bucket[c] + static_cast<std::size_t>(k)) & (bucket_head_.size() - 1)];
                if (node == kEndOfChain) continue;
                __builtin_prefetch(&nodes_[node]);
                first_nodes[chains++] = node;
                if (chains == kBatchColumns * kMaxColumnCells) {
                    if (chains_have_point_within(p, first_nodes, chains)) return true;
                    chains = 0;
                }
            }
        }
        columns = 0;
        return chains_have_point_within(p, first_nodes, chains);
    };
    for (std::int64_t x = lo.x; x <= hi.x; ++x) {
        for (std::int64_t y = lo.y; y <= hi.y; ++y) {
            column_bucket[columns] = bucket_of(x, y, lo.z);
            __builtin_prefetch(&bucket_head_[column_bucket[columns]]);
            if (++columns == kBatchColumns && batch_has_point_within()) return true;
        }
    }
    return batch_has_point_within();
}

bool SpatialHash::chains_have_point_within(const Vec3& p, const std::uint32_t* first_nodes, int chains) const {
    for (int c = 0; c < chains; ++c) {
        for (std::uint32_t i = first_nodes[c]; i != kEndOfChain; i = nodes_[i].next) {
            const Vec3 d = nodes_[i].point - p;
            if (dot(d, d) < min_distance_squared_) return true;
        }
    }
    return false;
}

void SpatialHash::insert(const Vec3& p) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
        throw std::invalid_argument("SpatialHash: point coordinates must be finite");
    ++count_;
    if (min_distance_ == 0) return;  // nothing will ever be looked up
    if (nodes_.size() >= kEndOfChain - 1) throw std::length_error("SpatialHash: too many points");
    nodes_.push_back({p, kEndOfChain});
    if (2 * nodes_.size() > bucket_head_.size()) {
        grow();
    } else {
        link(static_cast<std::uint32_t>(nodes_.size() - 1));
    }
}

void SpatialHash::reserve(std::size_t n) {
    if (min_distance_ == 0) return;
    n = std::min(n, kMaxPoints);
    nodes_.reserve(n);
    std::size_t buckets = bucket_head_.size();
    while (buckets < 2 * n) buckets *= 2;
    if (buckets == bucket_head_.size()) return;
    bucket_head_.assign(buckets, kEndOfChain);
    for (std::uint32_t i = 0; i < nodes_.size(); ++i) link(i);
}

void SpatialHash::link(std::uint32_t node) {
    const Cell c = cell_of(nodes_[node].point);
    std::uint32_t& head = bucket_head_[bucket_of(c.x, c.y, c.z)];
    nodes_[node].next = head;
    head = node;
}

void SpatialHash::grow() {
    bucket_head_.assign(bucket_head_.size() * 2, kEndOfChain);
    for (std::uint32_t i = 0; i < nodes_.size(); ++i) link(i);
}

}  // namespace massscene
