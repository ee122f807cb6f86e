#include "sim/replay_input.h"

#include <cmath>
#include <limits>
#include <string>

#include "absl/strings/str_cat.h"
#include "core/kinematics/kinematics.h"
#include "sim/schedule.h"

namespace foothold::sim {
namespace {

absl::Status Invalid(const std::string& field, const std::string& problem) {
  return absl::InvalidArgumentError(absl::StrCat(field, " ", problem));
}

bool AllFinite(const Eigen::VectorXd& v) { return v.allFinite(); }

// True if `state` names only contacts the robot has.
bool Within(const robot::RobotModel& model, pim::ContactState state) {
  const int n = model.num_contacts();
  return n >= 32 || (state >> n) == 0;
}

// A number option: finite (or +infinity where allowed) and at least `min` (strictly above it
// when `strict`).
absl::Status CheckNumber(const std::string& field, double v, double min, bool strict,
                         bool inf_ok = false) {
  const bool finite = std::isfinite(v) || (inf_ok && v == std::numeric_limits<double>::infinity());
  if (!finite || v < min || (strict && v == min)) {
    return Invalid(field, absl::StrCat("must be ", strict ? "> " : ">= ", min,
                                       inf_ok ? "" : " and finite", ", got ", v));
  }
  return absl::OkStatus();
}

absl::Status CheckOptions(const ReplayOptions& o) {
  const ScheduleOptions& s = o.schedule;
  for (absl::Status st :
       {CheckNumber("options.schedule.point_speed", s.point_speed, 0.0, true),
        CheckNumber("options.schedule.dwell", s.dwell, 0.0, false),
        CheckNumber("options.schedule.settle", s.settle, 0.0, false),
        CheckNumber("options.schedule.hold", s.hold, 0.0, false),
        CheckNumber("options.kp", o.kp, 0.0, false), CheckNumber("options.kd", o.kd, 0.0, false),
        CheckNumber("options.sample_rate", o.sample_rate, 0.0, true),
        CheckNumber("options.contact_slack", o.contact_slack, 0.0, false),
        CheckNumber("options.merge_gap", o.merge_gap, 0.0, false),
        CheckNumber("options.abort_com_height_deviation", o.abort_com_height_deviation, 0.0, true,
                    true)}) {
    if (!st.ok()) return st;
  }
  return absl::OkStatus();
}

absl::Status CheckWaypoint(const robot::RobotModel& model, const pim::Waypoint& w,
                           const std::string& field) {
  if (w.q.size() != model.num_dofs()) {
    return Invalid(field + ".q", absl::StrCat("has ", w.q.size(), " entries; the robot has ",
                                              model.num_dofs(), " dofs"));
  }
  if (!AllFinite(w.q)) return Invalid(field + ".q", "is not finite");
  // Beyond this no robot is anywhere near a recovery ground (and MuJoCo calls 1e10 a bad number).
  constexpr double kFar = 1e6;  // m, rad
  if (w.q.cwiseAbs().maxCoeff() > kFar) {
    return Invalid(field + ".q", absl::StrCat("has an entry beyond ", kFar, " (",
                                              w.q.cwiseAbs().maxCoeff(), ")"));
  }
  if (w.torque.size() != model.num_joints()) {
    return Invalid(field + ".torque",
                   absl::StrCat("has ", w.torque.size(), " entries; the robot has ",
                                model.num_joints(), " joints"));
  }
  if (!AllFinite(w.torque)) return Invalid(field + ".torque", "is not finite");
  if (w.contacts.size() != w.forces.size()) {
    return Invalid(field + ".forces", absl::StrCat("has ", w.forces.size(), " entries for ",
                                                   w.contacts.size(), " contacts"));
  }
  if (!Within(model, w.state)) {
    return Invalid(field + ".state",
                   absl::StrCat("names a contact the robot (", model.num_contacts(),
                                " contacts) does not have"));
  }
  return absl::OkStatus();
}

absl::Status CheckWaypoints(const robot::RobotModel& model, const geometry::Surface& ground,
                            const std::vector<pim::Waypoint>& waypoints) {
  if (waypoints.empty()) return Invalid("waypoints", "is empty: there is no plan to replay");
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if (absl::Status s = CheckWaypoint(model, waypoints[i], absl::StrCat("waypoints[", i, "]"));
        !s.ok())
      return s;
  }
  const std::vector<double> travel = CumulativeTravel(model, waypoints);
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    if (waypoints[i].state != waypoints[i - 1].state && travel[i] - travel[i - 1] > 1e-6) {
      return Invalid(
          absl::StrCat("waypoints[", i, "]"),
          absl::StrCat("changes the contact state while moving (", travel[i] - travel[i - 1],
                       " m from the waypoint before); a plan changes contacts in place"));
    }
  }
  // Starting inside the ground would start with a violent push out of it.
  const kinematics::Kinematics k(model, waypoints[0].q);
  for (int c = 0; c < model.num_contacts(); ++c) {
    const double d = ground.SignedDistance(k.ContactPosition(c));
    if (d < -1e-3) {
      return Invalid("waypoints[0].q", absl::StrCat("puts contact ", model.contacts()[c].name, " ",
                                                    -d, " m below the ground"));
    }
  }
  return absl::OkStatus();
}

absl::Status CheckStanding(const robot::RobotModel& model, const pim::StandingGoal& g) {
  if (g.feet == 0 || !Within(model, g.feet)) {
    return Invalid("standing.feet", "must name one or more of the robot's contacts");
  }
  if (g.upright_link < 0 || g.upright_link >= model.num_links()) {
    return Invalid("standing.upright_link", absl::StrCat("is ", g.upright_link, "; the robot has ",
                                                         model.num_links(), " links"));
  }
  if (g.height_point < 0 || g.height_point >= model.num_contacts()) {
    return Invalid("standing.height_point", absl::StrCat("is ", g.height_point, "; the robot has ",
                                                         model.num_contacts(), " contacts"));
  }
  if (absl::Status s = CheckNumber("standing.upright_tolerance", g.upright_tolerance, 0.0, false);
      !s.ok())
    return s;
  if (!std::isfinite(g.min_height)) return Invalid("standing.min_height", "is not finite");
  return absl::OkStatus();
}

}  // namespace

absl::Status CheckReplayInput(const robot::RobotModel& model, const geometry::Surface& ground,
                              const std::vector<pim::Waypoint>& waypoints,
                              const Eigen::VectorXd& torque_limits,
                              const pim::StandingGoal& standing, const ReplayOptions& options) {
  if (model.num_links() > 64) return Invalid("model", "has more than 64 links");
  if (ground.num_loops() != 1 || ground.loops()[0].shape != geometry::LoopShape::kProfile) {
    return Invalid("ground", absl::StrCat("'", ground.name(),
                                          "' must be one open profile (a recovery ground)"));
  }
  if (torque_limits.size() != model.num_joints()) {
    return Invalid("torque_limits",
                   absl::StrCat("has ", torque_limits.size(), " entries; the robot has ",
                                model.num_joints(), " joints"));
  }
  for (int j = 0; j < torque_limits.size(); ++j) {
    if (absl::Status s =
            CheckNumber(absl::StrCat("torque_limits[", j, "] (", model.joints()[j].name, ")"),
                        torque_limits[j], 0.0, false);
        !s.ok()) {
      return s;
    }
  }
  if (absl::Status s = CheckOptions(options); !s.ok()) return s;
  if (absl::Status s = CheckStanding(model, standing); !s.ok()) return s;
  if (absl::Status s = CheckWaypoints(model, ground, waypoints); !s.ok()) return s;
  const Schedule schedule(model, waypoints, options.schedule);
  if (schedule.end() > kMaxReplaySeconds) {
    return Invalid("waypoints", absl::StrCat("would take ", schedule.end(), " s to replay at ",
                                             options.schedule.point_speed, " m/s, more than ",
                                             kMaxReplaySeconds, " s"));
  }
  return absl::OkStatus();
}

}  // namespace foothold::sim
