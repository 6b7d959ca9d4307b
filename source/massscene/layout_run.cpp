#include "massscene/layout_run.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "massscene/boundary.h"
#include "massscene/placement/inside_sampler.h"
#include "massscene/placement/on_top_sampler.h"
#include "massscene/placement/surface_chord_sampler.h"
#include "massscene/placement/surface_probe_sampler.h"

namespace massscene {

namespace {

const LayoutParams& checked(const LayoutParams& params) {
    if (params.count < 0) throw std::invalid_argument("count must be >= 0");
    if (!(params.min_distance >= 0) || !std::isfinite(params.min_distance))
        throw std::invalid_argument("min_distance must be finite and >= 0");
    if (params.tries < 1) throw std::invalid_argument("tries must be >= 1");
    if (params.count > LayoutRun::max_count(params)) throw std::invalid_argument("count above max_count()");
    return params;
}

bool is_finite(const Box& b) {
    return std::isfinite(b.min.x) && std::isfinite(b.min.y) && std::isfinite(b.min.z) && std::isfinite(b.max.x) &&
           std::isfinite(b.max.y) && std::isfinite(b.max.z);
}

}  // namespace

LayoutRun::LayoutRun(const LayoutParams& params, const Geometry& geometry, UniformSource& uniforms)
    : params_(checked(params)),
      geometry_(geometry),
      uniforms_(uniforms),
      bounds_(geometry.bounds()),
      accepted_(params.min_distance) {
    if (!is_finite(bounds_)) throw std::invalid_argument("the object is unbounded");
    solid_outside_ = solid_outside_bounds(geometry_, bounds_);
}

bool LayoutRun::sample(Candidate& out) {
    switch (params_.placement) {
        case Placement::Inside: return sample_inside(geometry_, bounds_, uniforms_, out);
        case Placement::OnTop: return sample_on_top(geometry_, bounds_, uniforms_, solid_outside_, out);
        case Placement::SurfaceChord:
            return sample_surface_chord(geometry_, bounds_, uniforms_, solid_outside_, out);
        case Placement::SurfaceProbe:
            return sample_surface_probe(geometry_, bounds_, uniforms_, params_.probe_radius, out);
        case Placement::SurfaceUniform:
            if (!surface_uniform_) surface_uniform_.emplace(geometry_, bounds_);
            return surface_uniform_->sample(uniforms_, out);
    }
    return false;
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
    for (long slice = 0; found_ < params_.count; ++slice) {
        if (consecutive_failures_ >= params_.tries) {
            stopped_early_ = true;
            return Step::Done;
        }
        if (slice == max_tries) return Step::Busy;
        ++tries_total_;
        if (!sample(pending_) || accepted_.has_point_within(pending_.point)) {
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
