#include "core/pim/named_poses.h"

#include <algorithm>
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

constexpr double kDeg = std::numbers::pi / 180.0;
// Arc length from the knees to the elbow in the curled pose: the forearm lies just in front of
// the knees, as far as the folded torso and upper arm reach.
constexpr double kCurledKneeToElbow = 0.15;

struct Layout {
  std::vector<std::string> contacts;  // in order along the ground
  std::vector<int> side;              // direction of each step along the ground
  // Per step: the arc length between the two contacts, or kRigid when they share a link (then
  // their distance is fixed and the step is a chord).
  std::vector<double> gap;
  Eigen::VectorXd seed_joints;        // knee, hip, shoulder, elbow
  double seed_pitch = 0.0;
  double seed_height = 0.0;
};

constexpr double kRigid = -1.0;

absl::StatusOr<Layout> LayoutOf(const std::string& name) {
  Layout l;
  l.seed_joints = Eigen::Vector4d(0.0, 0.0, std::numbers::pi, 0.0);
  if (name == "prone") {
    l.contacts = {"toe", "knee", "hip", "shoulder", "elbow", "hand"};
    l.side = {+1, +1, +1, +1, +1};
    l.gap.assign(5, kRigid);
    l.seed_pitch = -std::numbers::pi / 2 + 0.4;
    l.seed_height = 0.12;
    return l;
  }
  if (name == "curled") {
    // Folded face down on the knees ("turtle"): shins on the ground, hips over the heels, the
    // torso on the thighs and the forearm flat in front of the knees.
    l.contacts = {"toe", "knee", "elbow", "hand"};
    l.side = {+1, +1, +1};
    l.gap = {kRigid, kCurledKneeToElbow, kRigid};
    l.seed_joints = Eigen::Vector4d(150 * kDeg, -140 * kDeg, 100 * kDeg, 30 * kDeg);
    l.seed_pitch = -std::numbers::pi / 2 + 0.4;
    l.seed_height = 0.12;
    return l;
  }
  if (name == "supine") {
    l.contacts = {"heel", "knee", "hip", "shoulder", "elbow", "hand"};
    l.side = {-1, -1, -1, -1, -1};
    l.gap.assign(5, kRigid);
    l.seed_pitch = std::numbers::pi / 2;
    return l;
  }
  if (name == "side") {
    return absl::InvalidArgumentError(
        "start pose 'side': a planar robot moves in its sagittal plane and cannot lie on its side; "
        "the nearest planar pose is 'curled' (folded on the knees); give another pose or a configuration");
  }
  return absl::InvalidArgumentError(absl::StrCat("start pose '", name, "' is not one of: ",
                                                 absl::StrJoin(PoseNames(), ", ")));
}

}  // namespace

std::vector<std::string> PoseNames() { return {"prone", "supine", "curled"}; }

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
  // Consecutive contacts share a link, so their distance is fixed: walk the ground by chords
  // (or by the layout's gap), from a first contact placed so that the pose is centred on the
  // middle of the profile.
  const ContactGeometry geometry(model);
  double span = 0.0;
  for (std::size_t i = 1; i < ids.size(); ++i) {
    const double gap = layout->gap[i - 1];
    span += gap == kRigid ? geometry.RigidDistance(ids[i - 1], ids[i]).value_or(0.0) : gap;
  }
  const double s0 = 0.5 * ground.total_length() - 0.5 * layout->side[0] * span;
  std::vector<ik::SurfaceTarget> targets = {{ids[0], std::clamp(s0, 0.0, ground.total_length())}};
  for (std::size_t i = 1; i < ids.size(); ++i) {
    const double gap = layout->gap[i - 1];
    std::optional<double> s;
    if (gap == kRigid) {
      const std::optional<double> d = geometry.RigidDistance(ids[i - 1], ids[i]);
      if (d) s = ChordPoint(ground, targets.back().s, *d, layout->side[i - 1]);
    } else {
      s = targets.back().s + layout->side[i - 1] * gap;
      if (*s < 0.0 || *s > ground.total_length()) s.reset();
    }
    if (!s) return absl::FailedPreconditionError(absl::StrCat("pose '", name, "' does not fit on ground ", ground.name()));
    targets.push_back({ids[i], *s});
  }
  Eigen::VectorXd seed = Eigen::VectorXd::Zero(model.num_dofs());
  seed[1] = layout->seed_height;
  seed[2] = layout->seed_pitch;
  seed.tail(4) = layout->seed_joints;
  seed = ik::AnchorSeed(model, seed, ids[0], ground.PointAt(targets[0].s).position);
  // On a curved ground the joints may not bend the way the ground does (a knee does not
  // hyperextend into a valley, an arm overhead does not reach past 180 degrees): then the pose
  // settles with one or two of its contacts off the ground.
  const PoseChecker poses(model, ground, model.torque_limits());
  std::string why = "no layout converged";
  // Layouts to try: all contacts, then without one of them, then without two (the first,
  // where the pose is anchored, always stays).
  std::vector<std::vector<std::size_t>> drops = {{}};
  for (std::size_t a = 1; a < targets.size(); ++a) drops.push_back({a});
  for (std::size_t a = 1; a < targets.size(); ++a) {
    for (std::size_t b = a + 1; b < targets.size(); ++b) drops.push_back({b, a});
  }
  for (const std::vector<std::size_t>& drop : drops) {
    std::vector<ik::SurfaceTarget> held = targets;
    for (std::size_t i : drop) held.erase(held.begin() + static_cast<std::ptrdiff_t>(i));
    const ik::IkResult r = ik::SolveIkOnSurface(model, ground, held, seed);
    if (!r.converged) {
      if (drop.empty()) why = r.reason;
      continue;
    }
    std::string bad;
    if (poses.Feasible(r.q, poses.Touching(r.q), {}, nullptr, &bad)) return r.q;
    if (drop.empty()) why = bad;
  }
  return absl::FailedPreconditionError(absl::StrCat("pose '", name, "' cannot rest on ground ", ground.name(), ": ", why));
}


}  // namespace foothold::pim
