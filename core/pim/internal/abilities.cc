#include "absl/strings/str_format.h"
#include "core/geometry/surface_json.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/standing.h"
#include "core/pim/recovery_query.h"

namespace foothold::pim {

Abilities AssessOnFlatGround(const robot::RobotModel& model, double margin) {
  Abilities out;
  geometry::Loop floor;
  floor.shape = geometry::LoopShape::kProfile;
  floor.vertices = {{-10.0, 0.0}, {10.0, 0.0}};
  floor.friction = model.default_friction();
  absl::StatusOr<geometry::Surface> flat = geometry::MakeSurface("flat", {floor});
  if (!flat.ok()) {
    out.cannot_stand = std::string(flat.status().message());
    return out;
  }
  for (const std::string& name : PoseNames()) {
    absl::StatusOr<Eigen::VectorXd> q = NamedPose(model, *flat, name);
    if (q.ok()) {
      out.fallen_poses.push_back(name);
    } else {
      out.missing_poses.push_back(name + ": " + std::string(q.status().message()));
    }
  }
  absl::StatusOr<StandingGoal> standing = StandingFor(model);
  if (!standing.ok()) {
    out.cannot_stand = std::string(standing.status().message());
    return out;
  }
  standing->support_margin = margin;
  out.can_stand = !StandingPoses(model, *flat, *standing, 0.3, 1).empty();
  if (!out.can_stand) {
    out.cannot_stand = absl::StrFormat(
        "no upright pose on its feet keeps its centre of mass %.3g m inside them in equilibrium "
        "under its own torque limits",
        margin);
  }
  return out;
}

}  // namespace foothold::pim
