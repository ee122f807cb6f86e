#include "core/pim/build_estimate.h"

#include "absl/strings/str_format.h"
#include "core/pim/contact_state.h"
#include "core/pim/roadmap.h"
#include "core/pim/sampling.h"
#include "core/pim/torque_need.h"

namespace foothold::pim {

BuildEstimate EstimateBuild(const robot::RobotModel& model, const geometry::Surface& surface,
                            const RecoveryBuildParams& params) {
  const ContactGeometry geometry(model);
  const std::size_t per_sample = static_cast<std::size_t>(std::max(1, params.select.per_sample));
  BuildEstimate e;
  for (ContactState state = 1; state < (ContactState{1} << model.num_contacts()); ++state) {
    const std::size_t n = SampleState(state, geometry, surface, params.sampling).size();
    e.states += n > 0;
    e.samples += n;
  }
  e.vertices = e.samples * per_sample + params.extra_poses.size();
  e.edges = e.vertices * kEdgesPerVertex;

  const std::size_t joints = static_cast<std::size_t>(model.num_joints());
  const std::size_t need = joints * (1 + kNumCaps) * sizeof(float);
  const std::size_t pose = sizeof(Eigen::VectorXd) + static_cast<std::size_t>(model.num_dofs()) * sizeof(double);
  const std::size_t vertex = sizeof(Vertex) + pose + need + 2 * sizeof(int);  // + by_state_, offsets_
  const std::size_t edge = sizeof(Edge) + need + kPathPosesPerEdge * pose;
  e.bytes = e.vertices * vertex + e.edges * edge;
  return e;
}

absl::Status CheckBuildSize(const robot::RobotModel& model, const geometry::Surface& surface,
                            const RecoveryBuildParams& params, std::size_t max_bytes) {
  if (max_bytes == 0) return absl::OkStatus();
  const BuildEstimate e = EstimateBuild(model, surface, params);
  if (e.bytes <= max_bytes) return absl::OkStatus();
  return absl::ResourceExhaustedError(absl::StrFormat(
      "a recovery map at lattice step %g m on '%s' could need up to %.1f MiB in memory (%zu "
      "samples in %zu contact states: up to %zu vertices, about %zu edges), over the %.1f MiB "
      "limit; use a larger lattice step",
      params.sampling.step, surface.name(), e.bytes / 1048576.0, e.samples, e.states,
      e.vertices, e.edges, max_bytes / 1048576.0));
}

}  // namespace foothold::pim
