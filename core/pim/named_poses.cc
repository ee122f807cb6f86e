#include "core/pim/named_poses.h"

#include <cmath>
#include <numbers>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/ik/ik.h"
#include "core/pim/pose_check.h"
#include "core/pim/sampling.h"

namespace foothold::pim {
namespace {

struct Layout {
  std::vector<std::string> contacts;  // in order along the ground
  std::vector<int> side;              // direction of each step along the ground
  Eigen::VectorXd seed_joints;        // knee, hip, shoulder, elbow
  double seed_pitch = 0.0;
  double seed_height = 0.0;
};

absl::StatusOr<Layout> LayoutOf(const std::string& name) {
  Layout l;
  l.seed_joints = Eigen::Vector4d(0.0, 0.0, std::numbers::pi, 0.0);
  if (name == "prone") {
    l.contacts = {"toe", "knee", "hip", "shoulder", "elbow", "hand"};
    l.side = {+1, +1, +1, +1, +1};
    l.seed_pitch = -std::numbers::pi / 2 + 0.4;
    l.seed_height = 0.12;
    return l;
  }
  if (name == "supine") {
    l.contacts = {"heel", "knee", "hip", "shoulder", "elbow", "hand"};
    l.side = {-1, -1, -1, -1, -1};
    l.seed_pitch = std::numbers::pi / 2;
    return l;
  }
  return absl::InvalidArgumentError(absl::StrCat("start pose '", name, "' is not one of: ",
                                                 absl::StrJoin(PoseNames(), ", ")));
}

}  // namespace

std::vector<std::string> PoseNames() { return {"prone", "supine"}; }

absl::StatusOr<Eigen::VectorXd> NamedPose(const robot::RobotModel& model,
                                          const geometry::Surface& ground,
                                          const std::string& name) {
  absl::StatusOr<Layout> layout = LayoutOf(name);
  if (!layout.ok()) return layout.status();
  if (model.num_joints() != 4) {
    return absl::FailedPreconditionError(absl::StrCat(
        "named poses are defined for skeleton5's chain (4 joints); robot ", model.name(),
        " has ", model.num_joints(), ": give the start as a configuration"));
  }
  std::vector<int> ids;
  for (const std::string& c : layout->contacts) {
    const std::optional<int> id = model.FindContact(c);
    if (!id) return absl::FailedPreconditionError(absl::StrCat("robot ", model.name(), " has no contact '", c, "'"));
    ids.push_back(*id);
  }
  // Consecutive contacts share a link, so their distance is fixed: walk the ground by chords.
  const ContactGeometry geometry(model);
  std::vector<ik::SurfaceTarget> targets = {{ids[0], 0.5 * ground.total_length()}};
  for (std::size_t i = 1; i < ids.size(); ++i) {
    const std::optional<double> d = geometry.RigidDistance(ids[i - 1], ids[i]);
    const std::optional<double> s =
        d ? ChordPoint(ground, targets.back().s, *d, layout->side[i - 1]) : std::nullopt;
    if (!s) return absl::FailedPreconditionError(absl::StrCat("pose '", name, "' does not fit on ground ", ground.name()));
    targets.push_back({ids[i], *s});
  }
  Eigen::VectorXd seed = Eigen::VectorXd::Zero(model.num_dofs());
  seed[1] = layout->seed_height;
  seed[2] = layout->seed_pitch;
  seed.tail(4) = layout->seed_joints;
  seed = ik::AnchorSeed(model, seed, ids[0], ground.PointAt(targets[0].s).position);
  const ik::IkResult r = ik::SolveIkOnSurface(model, ground, targets, seed);
  if (!r.converged) {
    return absl::FailedPreconditionError(absl::StrCat("pose '", name, "' cannot lie on ground ", ground.name(), ": ", r.reason));
  }
  const PoseChecker poses(model, ground, model.torque_limits());
  std::string why;
  if (!poses.Feasible(r.q, poses.Touching(r.q), {}, nullptr, &why)) {
    return absl::FailedPreconditionError(absl::StrCat("pose '", name, "' does not rest on ground ", ground.name(), ": ", why));
  }
  return r.q;
}

}  // namespace foothold::pim
