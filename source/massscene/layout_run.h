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
    SurfaceMethod method = SurfaceMethod::Uniform;
    double probe_radius = 0;  // 0: default_probe_radius()
    long count = 0;
    double min_distance = 0;
    long tries = kDefaultTries;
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

    // The macro kept the last candidate.
    void accept();
    // The macro refused it: an unsuccessful try that blocks no other point.
    void reject();

    long found() const { return static_cast<long>(points_.size()); }
    long tries_total() const { return tries_total_; }
    bool stopped_early() const { return stopped_early_; }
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
    long consecutive_failures_ = 0;
    long tries_total_ = 0;
    bool stopped_early_ = false;
};

}  // namespace massscene

#endif  // MASSSCENE_LAYOUT_RUN_H
