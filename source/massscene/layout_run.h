// The #layout loop as a state machine, because the parser interleaves it
// with macro calls:
//
//   LayoutRun run(params, geometry, stream);
//   Candidate c;
//   while (run.next_candidate(c)) {   // placement -> distance check
//       ... invoke the macro with c ...
//       macro_accepted ? run.accept() : run.reject();
//   }
//   if (run.stopped_early()) warn(run.found(), params.count);
//
// A caller that must stay responsive (the parser polls for a cancel) draws
// in slices instead: advance(c, k) makes at most k tries and may return
// Step::Busy, after which the caller polls and calls advance() again.
//
// Memory: a run stores a point only where it is needed, storage_per_point()
// bytes for each accepted point: the point itself when keep_points (for the
// parser's `into`), and a spatial-hash node when min_distance > 0. A run
// with neither stores nothing per point, whatever its count.
#ifndef MASSSCENE_LAYOUT_RUN_H
#define MASSSCENE_LAYOUT_RUN_H

#include <optional>
#include <vector>

#include "massscene/geometry.h"
#include "massscene/placement/placement.h"
#include "massscene/placement/surface_uniform_sampler.h"
#include "massscene/spatial_hash.h"
#include "massscene/uniform_source.h"

namespace massscene {

// Consecutive unsuccessful tries before a layout gives up, when the scene
// gives no `tries`.
constexpr long kDefaultTries = 100000;

struct LayoutParams {
    Placement placement = Placement::Inside;
    double probe_radius = 0;  // SurfaceProbe; 0: default_probe_radius()
    long count = 0;
    double min_distance = 0;
    long tries = kDefaultTries;
    bool keep_points = true;  // points() holds the accepted points; else it stays empty
};

// The outcome of LayoutRun::advance().
enum class Step {
    Candidate,  // `out` holds a candidate: answer it with accept() or reject()
    Busy,       // the slice of tries ran out: call advance() again
    Done,       // count reached, or stopped early
};

class LayoutRun {
  public:
    // Throws std::invalid_argument for count < 0, min_distance < 0 or not
    // finite, tries < 1, or bounds that are not finite (the parser reports
    // these as parse errors first). geometry and uniforms must outlive the run.
    LayoutRun(const LayoutParams& params, const Geometry& geometry, UniformSource& uniforms);

    // Draws tries until one passes placement and the distance check. False
    // once `count` points are accepted, or after `tries` consecutive
    // unsuccessful tries (stopped_early() then). Every true return must be
    // answered by accept() or reject() before the next call.
    bool next_candidate(Candidate& out);

    // As next_candidate(), in slices of at most max_tries (>= 1) tries.
    Step advance(Candidate& out, long max_tries);

    // Bytes stored per accepted point for these parameters, including the
    // containers' growth (a vector doubles; the hash keeps at least twice as
    // many bucket heads as points): an upper bound for planning, not a
    // measurement. 0 when the run keeps nothing per point.
    static double storage_per_point(const LayoutParams& params);

    // The largest count the run can store (the spatial hash indexes its
    // nodes with 32 bits); the constructor throws std::invalid_argument above it.
    static long max_count(const LayoutParams& params);

    // The macro kept the last candidate.
    void accept();
    // The macro refused it: an unsuccessful try that blocks no other point.
    void reject();

    long found() const { return found_; }
    long tries_total() const { return tries_total_; }
    bool stopped_early() const { return stopped_early_; }
    // The accepted points in order; empty unless params.keep_points.
    const std::vector<Vec3>& points() const { return points_; }
    const LayoutParams& params() const { return params_; }

  private:
    bool sample(Candidate& out);

    LayoutParams params_;
    const Geometry& geometry_;
    UniformSource& uniforms_;
    Box bounds_;
    bool solid_outside_ = false;  // solid_outside_bounds(), asked once
    SpatialHash accepted_;
    std::optional<SurfaceUniformSampler> surface_uniform_;  // built on first use: its pilot costs
    std::vector<Vec3> points_;
    Candidate pending_;
    bool has_pending_ = false;
    long found_ = 0;
    long consecutive_failures_ = 0;
    long tries_total_ = 0;
    bool stopped_early_ = false;
};

}  // namespace massscene

#endif  // MASSSCENE_LAYOUT_RUN_H
