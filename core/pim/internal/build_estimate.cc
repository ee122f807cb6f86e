#include "core/pim/internal/build_estimate.h"

#include <algorithm>

#include "absl/strings/str_format.h"
#include "core/pim/contact_state.h"
#include "core/pim/internal/roadmap.h"
#include "core/pim/internal/sampling.h"
#include "core/pim/internal/torque_need.h"
#include "text/quote.h"

namespace foothold::pim {
namespace {

// Sets of 1..max_size of n joints: the singular candidates tried per seed.
double JointSets(int n, int max_size) {
  double total = 0.0, choose = 1.0;
  for (int k = 1; k <= max_size && k <= n; ++k) {
    choose = choose * (n - k + 1) / k;
    total += choose;
  }
  return total;
}

struct Sizes {
  std::size_t vertex = 0;  // bytes per vertex, edges aside
  std::size_t edge = 0;    // bytes per edge
};

Sizes SizesOf(const robot::RobotModel& model) {
  const std::size_t joints = static_cast<std::size_t>(model.num_joints());
  const std::size_t need = joints * (1 + kNumCaps) * sizeof(float);
  const std::size_t pose =
      sizeof(Eigen::VectorXd) + static_cast<std::size_t>(model.num_dofs()) * sizeof(double);
  return {sizeof(Vertex) + pose + need + 2 * sizeof(int),  // + by_state_, offsets_
          sizeof(Edge) + need + kPathPosesPerEdge * pose};
}

bool Over(const BuildEstimate& e, const EstimateStop& stop) {
  return (stop.max_bytes > 0 && e.bytes > stop.max_bytes) ||
         (stop.max_seconds > 0 && e.seconds > stop.max_seconds);
}

}  // namespace

BuildEstimate EstimateBuild(const robot::RobotModel& model, const geometry::Surface& surface,
                            const RecoveryBuildParams& params, const EstimateStop& stop) {
  const ContactGeometry geometry(model);
  const std::size_t per_sample = static_cast<std::size_t>(std::max(1, params.select.per_sample));
  const Sizes sizes = SizesOf(model);
  const double per_solve = (4.0 + std::max(0, params.select.random_candidates)) *
                           (1.0 + JointSets(model.num_joints(), params.select.max_straight)) *
                           model.num_dofs();
  BuildEstimate e;
  e.vertices = params.extra_poses.size();
  for (ContactState state = 1; state < (ContactState{1} << model.num_contacts()); ++state) {
    // `stop` ends the enumeration inside a state too.
    const std::size_t n = SampleState(state, geometry, surface, params.sampling, stop.stop).size();
    if (stop.stop.ShouldStop()) {
      e.complete = false;
      e.timed_out = true;
      break;
    }
    e.states += n > 0;
    e.samples += n;
    e.vertices += n * per_sample;
    e.edges = e.vertices * kEdgesPerVertex;
    e.bytes = e.vertices * sizes.vertex + e.edges * sizes.edge;
    e.work += static_cast<double>(n) * per_solve * (1 + NumActive(state));
    e.seconds = e.work * kSecondsPerWorkUnit;
    ++e.states_counted;
    if (Over(e, stop)) {
      e.complete = false;
      break;
    }
  }
  return e;
}

absl::Status CheckBuildSize(const robot::RobotModel& model, const geometry::Surface& surface,
                            const RecoveryBuildParams& params, std::size_t max_bytes,
                            double max_seconds) {
  if (max_bytes == 0 && max_seconds == 0) return absl::OkStatus();
  EstimateStop stop{max_bytes, max_seconds, Termination().WithTimeout(kMaxEstimateTime)};
  const BuildEstimate e = EstimateBuild(model, surface, params, stop);
  const std::size_t all_states = (std::size_t{1} << model.num_contacts()) - 1;
  const std::string counted = absl::StrFormat(
      "%s%zu samples in %zu contact states%s: up to %zu vertices, about %zu edges",
      e.complete ? "" : "at least ", e.samples, e.states,
      e.complete ? "" : absl::StrFormat(" (counted %zu of %zu)", e.states_counted, all_states),
      e.vertices, e.edges);
  if (e.timed_out) {
    return absl::ResourceExhaustedError(absl::StrFormat(
        "a recovery map at lattice step %g m on %s has too many samples to count within %d "
        "ms (%s, %.1f MiB so far); use a larger lattice step or a robot with fewer contacts",
        params.sampling.step, QuoteText(surface.name()), static_cast<int>(kMaxEstimateTime.count()),
        counted, e.bytes / 1048576.0));
  }
  if (max_bytes > 0 && e.bytes > max_bytes) {
    return absl::ResourceExhaustedError(absl::StrFormat(
        "a recovery map at lattice step %g m on %s could need up to %.1f MiB in memory (%s), "
        "over the %.1f MiB limit; use a larger lattice step",
        params.sampling.step, QuoteText(surface.name()), e.bytes / 1048576.0, counted,
        max_bytes / 1048576.0));
  }
  if (max_seconds > 0 && e.seconds > max_seconds) {
    return absl::ResourceExhaustedError(absl::StrFormat(
        "a recovery map of the %d-joint robot %s at lattice step %g m on %s could take "
        "%s%.0f minutes to build (%s; the IK work grows with the joints), over the %.0f minute "
        "limit; use a larger lattice step or a robot with fewer joints",
        model.num_joints(), QuoteText(model.name()), params.sampling.step,
        QuoteText(surface.name()), e.complete ? "about " : "more than ", e.seconds / 60.0, counted,
        max_seconds / 60.0));
  }
  return absl::OkStatus();
}

}  // namespace foothold::pim
