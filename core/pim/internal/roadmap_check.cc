#include "core/pim/internal/roadmap_check.h"

#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"
#include "core/pim/internal/torque_need.h"

namespace foothold::pim {
namespace {

absl::Status Lie(const std::string& what) {
  return absl::DataLossError(absl::StrCat("recovery map bytes are inconsistent: ", what));
}

bool FinitePose(const Eigen::VectorXd& q, int dofs) { return q.size() == dofs && q.allFinite(); }

bool SoundNeed(const TorqueNeed& need, int joints) {
  if (need.sufficient.size() != static_cast<std::size_t>(joints) ||
      need.necessary.size() != static_cast<std::size_t>(joints) * kNumCaps ||
      !(need.ratio >= 0.0f)) {
    return false;
  }
  for (float x : need.sufficient) {
    if (!(x >= 0.0f)) return false;  // NaN too; +inf is "no equilibrium"
  }
  for (float x : need.necessary) {
    if (!(x >= 0.0f)) return false;
  }
  return true;
}

absl::Status CheckInfo(const RecoveryMapInfo& info) {
  if (!(info.lattice_step > 0.0) || !std::isfinite(info.lattice_step)) return Lie("lattice step");
  if (info.coarsest_step != 0.0 &&
      !(info.coarsest_step >= 2.0 * info.lattice_step && std::isfinite(info.coarsest_step))) {
    return Lie("coarsest step");
  }
  if (!(info.resolution > 0.0) || !std::isfinite(info.resolution)) return Lie("resolution");
  if (info.build_limits.size() < 1 || info.build_limits.size() > robot::kMaxJoints) {
    return Lie("build limits");
  }
  for (double b : info.build_limits) {
    if (!(b > 0.0) || !std::isfinite(b)) return Lie("a build limit");
  }
  return absl::OkStatus();
}

absl::Status CheckEdge(const Edge& e, std::size_t i, std::size_t vertices, int dofs, int joints) {
  const std::string at = absl::StrCat("edge ", i);
  if (e.from < 0 || e.to < 0 || static_cast<std::size_t>(e.from) >= vertices ||
      static_cast<std::size_t>(e.to) >= vertices) {
    return Lie(at + " joins vertices that do not exist");
  }
  if (static_cast<int>(e.kind) > static_cast<int>(EdgeKind::kBreak)) return Lie(at + " kind");
  if (e.direction < -1 || e.direction > 1) return Lie(at + " direction");
  if (e.contact < -1 || e.contact >= robot::kMaxContacts) return Lie(at + " contact");
  if (e.sliding >> robot::kMaxContacts) return Lie(at + " sliding contacts");
  if (!std::isfinite(e.shift) || !(e.travel >= 0.0f) || !std::isfinite(e.travel)) {
    return Lie(at + " shift or travel");
  }
  if (!SoundNeed(e.need, joints)) return Lie(at + " torque need");
  for (const Eigen::VectorXd& q : e.path) {
    if (!FinitePose(q, dofs)) return Lie(at + " path pose");
  }
  return absl::OkStatus();
}

}  // namespace

std::size_t MinVertexBytes(int dofs, int joints) {
  // state, lattice flag, pose, need (ratio, sufficient, necessary)
  return 4 + 1 + 8 * static_cast<std::size_t>(dofs) +
         4 * (1 + static_cast<std::size_t>(joints) * (1 + kNumCaps));
}

std::size_t MinEdgeBytes(int joints) {
  // from, to, kind, contact, sliding, direction, travel, shift, need, path length
  return 4 + 4 + 1 + 1 + 4 + 1 + 4 + 8 +
         4 * (1 + static_cast<std::size_t>(joints) * (1 + kNumCaps)) + 4;
}

absl::Status CheckRoadmapParts(const RecoveryMapInfo& info, const std::vector<Vertex>& vertices,
                               const std::vector<Edge>& edges) {
  if (absl::Status s = CheckInfo(info); !s.ok()) return s;
  const int joints = static_cast<int>(info.build_limits.size());
  const int dofs = robot::kBaseDofs + joints;
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    const Vertex& x = vertices[v];
    const std::string at = absl::StrCat("vertex ", v);
    if (x.state == 0 || (x.state >> robot::kMaxContacts) != 0) return Lie(at + " contact state");
    if (!FinitePose(x.q, dofs)) return Lie(at + " pose");
    if (!SoundNeed(x.need, joints)) return Lie(at + " torque need");
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (absl::Status s = CheckEdge(edges[i], i, vertices.size(), dofs, joints); !s.ok()) return s;
  }
  return absl::OkStatus();
}

absl::Status CheckRoadmapFits(const Roadmap& map, const robot::RobotModel& model) {
  const std::string robot = absl::StrCat("the map does not fit robot '", model.name(), "': ");
  if (map.info().build_limits.size() != model.num_joints()) {
    return absl::DataLossError(absl::StrCat(robot, "it has ", map.info().build_limits.size(),
                                            " build limits, the robot ", model.num_joints(),
                                            " joints"));
  }
  const ContactState all = (ContactState{1} << model.num_contacts()) - 1;
  for (const Vertex& v : map.vertices()) {
    if (v.q.size() != model.num_dofs())
      return absl::DataLossError(robot + "a pose of another size");
    if ((v.state & ~all) != 0) return absl::DataLossError(robot + "a state with contacts it lacks");
  }
  for (const Edge& e : map.edges()) {
    if (e.contact >= model.num_contacts() || (e.sliding & ~all) != 0) {
      return absl::DataLossError(robot + "an edge on contacts it lacks");
    }
  }
  return absl::OkStatus();
}

}  // namespace foothold::pim
