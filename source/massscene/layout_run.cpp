#include "massscene/layout_run.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "massscene/boundary.h"
#include "massscene/placement/inside_sampler.h"
#include "massscene/placement/sampling.h"
#include "massscene/placement/surface_chord_sampler.h"
#include "massscene/placement/surface_probe_sampler.h"

namespace massscene {

namespace {

const LayoutParams& checked(const LayoutParams& params) {
    if (params.count < 0) throw std::invalid_argument("count must be >= 0");
    if (!(params.min_distance >= 0) || !std::isfinite(params.min_distance))
        throw std::invalid_argument("min_distance must be finite and >= 0");
    if (params.tries < 1) throw std::invalid_argument("tries must be >= 1");
    if (params.rate == 0 && params.count != kNoLimit && params.count > LayoutRun::max_count(params))
        throw std::invalid_argument("count above max_count()");
    if (params.grid && params.placement != Placement::Inside && params.placement != Placement::OnTop)
        throw std::invalid_argument("grid needs inside or on_top");
    if (params.grid && params.placement == Placement::OnTop &&
        !(params.direction.x == 0 && params.direction.z == 0 && params.direction.y < 0))
        throw std::invalid_argument("an on_top grid casts its rays along -y");
    if (!(params.rate >= 0) || !std::isfinite(params.rate)) throw std::invalid_argument("rate must be >= 0 and finite");
    if (params.rate > 0 && (params.grid || (params.placement != Placement::Inside &&
                                            params.placement != Placement::OnTop &&
                                            params.placement != Placement::SurfaceUniform)))
        throw std::invalid_argument("rate needs inside, on_top or on_surface uniform, without grid");
    if ((params.placement == Placement::Along) != (params.along != nullptr))
        throw std::invalid_argument("along needs a curve, and only along has one");
    if (params.closed && params.placement != Placement::Along) throw std::invalid_argument("closed needs along");
    return params;
}

bool is_finite(const Box& b) {
    return std::isfinite(b.min.x) && std::isfinite(b.min.y) && std::isfinite(b.min.z) && std::isfinite(b.max.x) &&
           std::isfinite(b.max.y) && std::isfinite(b.max.z);
}

}  // namespace

LayoutRun::LayoutRun(const LayoutParams& params, const Geometry& geometry, UniformSource& uniforms)
    : params_(checked(params)),
      geometry_(&geometry),
      uniforms_(uniforms),
      bounds_(geometry.bounds()),
      accepted_(params.min_distance) {
    if (params_.placement == Placement::Along) throw std::invalid_argument("along has no object");
    if (!is_finite(bounds_)) throw std::invalid_argument("the object is unbounded");
    // A count's worth of hash, up to a million points: a run that gives up early wastes little.
    constexpr long kReserveAtMost = 1 << 20;
    if (params_.count != kNoLimit && params_.rate == 0)
        accepted_.reserve(static_cast<std::size_t>(std::min(params_.count, kReserveAtMost)));
    solid_outside_ = solid_outside_bounds(*geometry_, bounds_);
    eps_ = boundary_epsilon(bounds_);
    if (params_.placement == Placement::OnTop) frame_ = on_top_frame(bounds_, params_.direction);
    if (params_.grid)
        lattice_.emplace(bounds_, params_.spacing, params_.jitter,
                         params_.placement == Placement::OnTop ? Lattice::Kind::Face : Lattice::Kind::Volume);
    if (params_.placement == Placement::Inside && !params_.grid && params_.proposal == Proposal::Regions) {
        try {
            BoxCover cover(geometry_->inside_cover());
            const Vec3 d = bounds_.diagonal();
            // Only a cover smaller than the box saves tries.
            if (cover.total_volume() < d.x * d.y * d.z) cover_.emplace(std::move(cover));
        } catch (const std::invalid_argument&) {
            // no cover, or one without volume: the bounds find what there is
        }
    }
    if (params_.rate > 0) {
        clock_.emplace(params_.rate);
        if (params_.placement == Placement::SurfaceUniform) start_surface_uniform();
    }
}

void LayoutRun::start_surface_uniform() {
    surface_started_ = true;
    if (params_.proposal == Proposal::Regions) {
        std::vector<SurfacePiece> pieces = geometry_->surface_pieces();
        if (!pieces.empty()) {
            try {
                surface_pieces_.emplace(*geometry_, bounds_, std::move(pieces));
                return;
            } catch (const std::invalid_argument&) {
                surface_pieces_.reset();  // no piece with area (degenerate hulls): the bounds will do
            }
        }
    }
    surface_uniform_.emplace(*geometry_, bounds_);
}

bool LayoutRun::crossing_bounds_proven() const {
    if (params_.placement != Placement::SurfaceUniform) return true;
    return surface_pieces_ && surface_pieces_->exact() && surface_pieces_->bound_violations() == 0;
}

LayoutRun::LayoutRun(const LayoutParams& params, UniformSource& uniforms)
    : params_(checked(params)), geometry_(nullptr), uniforms_(uniforms), accepted_(params.min_distance) {
    if (params_.placement != Placement::Along) throw std::invalid_argument("only along runs without an object");
    row_.emplace(*params_.along, params_.count, params_.closed);
}

double LayoutRun::proposal_measure() const {
    if (lattice_ || row_) return 0;
    const Vec3 d = bounds_.diagonal();
    switch (params_.placement) {
        case Placement::Inside: return cover_ ? cover_->total_volume() : d.x * d.y * d.z;
        case Placement::OnTop: return frame_.area();
        case Placement::SurfaceUniform: {
            if (surface_pieces_) return surface_pieces_->proposal_measure();
            const double r = bounding_sphere(bounds_).radius;
            const int k = surface_uniform_ ? surface_uniform_->crossing_bound() : 2;
            return 2 * kPi * r * r * k;
        }
        default: return 0;  // not uniform over a measure: rate is refused
    }
}

bool LayoutRun::sample(Candidate& out) {
    switch (params_.placement) {
        case Placement::Inside:
            return cover_ ? sample_inside_cover(*geometry_, *cover_, uniforms_, out)
                          : sample_inside(*geometry_, bounds_, uniforms_, out);
        case Placement::OnTop: return sample_on_top(*geometry_, frame_, eps_, uniforms_, solid_outside_, out);
        case Placement::SurfaceChord:
            return sample_surface_chord(*geometry_, bounds_, uniforms_, solid_outside_, out);
        case Placement::SurfaceProbe:
            return sample_surface_probe(*geometry_, bounds_, uniforms_, params_.probe_radius, out);
        case Placement::SurfaceUniform:
            if (!surface_started_) start_surface_uniform();
            return surface_pieces_ ? surface_pieces_->sample(uniforms_, out) : surface_uniform_->sample(uniforms_, out);
        case Placement::Along: break;
    }
    return false;
}

// A lattice point: inside as the inside sampler keeps it, on_top traced down from the frame.
bool LayoutRun::from_lattice(const Vec3& p, Candidate& out) {
    if (params_.placement == Placement::Inside) {
        if (!geometry_->inside(p)) return false;
        out = {p, Vec3(0, 1, 0), nullptr, Vec3(0, 0, 0)};
        return true;
    }
    return trace_on_top(*geometry_, frame_, Vec3(p.x, frame_.corner.y, p.z), eps_, solid_outside_, out);
}

LayoutRun::Draw LayoutRun::draw(Candidate& out) {
    if (row_) return row_->next(out) ? Draw::Candidate : Draw::Exhausted;
    if (lattice_) {
        Vec3 p;
        if (!lattice_->next(uniforms_, p)) return Draw::Exhausted;
        return from_lattice(p, out) ? Draw::Candidate : Draw::Miss;
    }
    if (clock_ && !clock_->next_try(proposal_measure(), uniforms_)) return Draw::Exhausted;
    return sample(out) ? Draw::Candidate : Draw::Miss;
}

// density -> avoid -> min_distance
bool LayoutRun::passes_filters(const Vec3& p) {
    if (params_.density && !keep_by_density(*params_.density, p, uniforms_)) return false;
    if (params_.avoid && !params_.avoid->allows(p)) return false;
    return !accepted_.has_point_within(p);
}

double LayoutRun::storage_per_point(const LayoutParams& params) {
    // A std::vector's capacity is at most twice its size.
    double bytes = params.keep_points ? 2.0 * sizeof(Vec3) : 0.0;
    if (params.min_distance > 0) bytes += SpatialHash::storage_per_point();
    return bytes;
}

long LayoutRun::max_count(const LayoutParams& params) {
    if (params.min_distance > 0) return static_cast<long>(SpatialHash::kMaxPoints);
    return std::numeric_limits<long>::max();
}

bool LayoutRun::next_candidate(Candidate& out) {
    Step step;
    while ((step = advance(out, std::numeric_limits<long>::max())) == Step::Busy) {
    }
    return step == Step::Candidate;
}

Step LayoutRun::advance(Candidate& out, long max_tries) {
    assert(!has_pending_ && "answer each candidate with accept() or reject()");
    assert(max_tries >= 1);
    for (long slice = 0; params_.rate > 0 || found_ < params_.count; ++slice) {
        if (exhausted_) return Step::Done;
        if (params_.rate == 0 && consecutive_failures_ >= params_.tries) {
            stopped_early_ = true;
            return Step::Done;
        }
        if (slice == max_tries) return Step::Busy;
        uniforms_.begin_candidate(static_cast<std::uint64_t>(tries_total_));
        const Draw drawn = draw(pending_);
        if (drawn == Draw::Exhausted) {
            exhausted_ = true;
            return Step::Done;
        }
        ++tries_total_;
        if (drawn == Draw::Miss || !passes_filters(pending_.point)) {
            ++consecutive_failures_;
            continue;
        }
        has_pending_ = true;
        out = pending_;
        return Step::Candidate;
    }
    return Step::Done;
}

void LayoutRun::accept() {
    assert(has_pending_);
    has_pending_ = false;
    ++found_;
    if (params_.keep_points) points_.push_back(pending_.point);
    if (params_.min_distance > 0) accepted_.insert(pending_.point);
    consecutive_failures_ = 0;
}

void LayoutRun::reject() {
    assert(has_pending_);
    has_pending_ = false;
    ++consecutive_failures_;
}

}  // namespace massscene
