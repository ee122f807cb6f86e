#include "server/simulate.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>

#include "server/recovery_points.h"
#include "server/validate.h"
#include "sim/replay.h"

namespace foothold::server {
namespace {

// Far beyond any robot or ground, and safe to square: the simulator refuses worse itself.
constexpr double kLargest = 1e6;

const char* KindName(sim::OffPlanKind kind) {
  switch (kind) {
    case sim::OffPlanKind::kMade:
      return "made";
    case sim::OffPlanKind::kBroken:
      return "broken";
    case sim::OffPlanKind::kLink:
      return "link";
  }
  return "unknown";
}

void SetDeviation(const sim::Deviation& d, v1::SimulatedDeviation* out) {
  out->set_distance(d.distance);
  out->set_point(d.point);
  out->set_time(d.time);
  out->set_waypoint(d.waypoint);
}

v1::Simulation ToProto(const sim::ReplayReport& r, const robot::RobotModel& model) {
  const RecoveryPoints points(model);
  v1::Simulation out;
  out.set_ends_standing(r.ends_standing);
  out.set_stays_standing(r.stays_standing);
  out.set_fell(r.aborted);
  SetDeviation(r.worst, out.mutable_worst());
  SetDeviation(r.worst_in_plan, out.mutable_worst_in_plan());
  for (int j = 0; j < model.num_joints() && j < r.peak_torque.size(); ++j) {
    (*out.mutable_peak_torque())[model.joints()[j].name] = r.peak_torque[j];
  }
  for (const sim::OffPlanContact& c : r.off_plan) {
    v1::SimulatedContact* e = out.add_off_plan();
    e->set_kind(KindName(c.kind));
    e->set_name(c.name);
    e->set_start(c.start);
    e->set_end(c.end);
    e->set_waypoint(c.waypoint);
  }
  for (double t : r.waypoint_times) out.add_waypoint_times(t);
  for (const sim::TrajectorySample& s : r.samples) {
    v1::SimulatedSample* p = out.add_samples();
    p->set_time(s.time);
    for (double v : s.q) p->add_q(v);
    for (double v : s.planned_q) p->add_planned_q(v);
    points.Fill(s.q, p->mutable_points());
  }
  out.set_simulated_seconds(r.simulated_seconds);
  out.set_cpu_seconds(r.cpu_seconds);
  out.set_timestep(r.timestep);
  out.set_summary(r.summary);
  return out;
}

absl::StatusOr<double> Finite(const std::string& field, double v) {
  if (!std::isfinite(v) || std::abs(v) > kLargest) {
    return absl::InvalidArgumentError(fmt::format("{} must be a finite number, got {}", field, v));
  }
  return v;
}

absl::StatusOr<pim::Waypoint> WaypointFromProto(const v1::RecoveryWaypoint& in, int i,
                                                const robot::RobotModel& model,
                                                const std::vector<std::string>& contacts) {
  const std::string field = fmt::format("plan.waypoints[{}]", i);
  pim::Waypoint w;
  if (in.q_size() != model.num_dofs()) {
    return absl::InvalidArgumentError(fmt::format("{}.q must have {} values for robot '{}', got {}",
                                                  field, model.num_dofs(), model.name(),
                                                  in.q_size()));
  }
  w.q.resize(model.num_dofs());
  for (int d = 0; d < in.q_size(); ++d) {
    absl::StatusOr<double> v = Finite(fmt::format("{}.q[{}]", field, d), in.q(d));
    if (!v.ok()) return v.status();
    w.q[d] = *v;
  }
  const std::optional<pim::ContactState> state = pim::StateFromName(in.state(), contacts);
  if (!state) {
    return absl::InvalidArgumentError(
        fmt::format("{}.state {} is not a contact state of robot '{}'", field, Quote(in.state()),
                    model.name()));
  }
  w.state = *state;
  w.contacts = pim::ActiveContacts(w.state);
  w.torque = Eigen::VectorXd::Zero(model.num_joints());
  for (int j = 0; j < model.num_joints(); ++j) {
    const auto it = in.tau().find(model.joints()[j].name);
    if (it == in.tau().end()) {
      return absl::InvalidArgumentError(
          fmt::format("{}.tau has no torque for joint {}", field, model.joints()[j].name));
    }
    absl::StatusOr<double> v = Finite(fmt::format("{}.tau[{}]", field, it->first), it->second);
    if (!v.ok()) return v.status();
    w.torque[j] = *v;
  }
  for (int c : w.contacts) {
    const auto it = in.forces().find(contacts[c]);
    if (it == in.forces().end()) {
      return absl::InvalidArgumentError(
          fmt::format("{}.forces has no force for contact {}", field, contacts[c]));
    }
    absl::StatusOr<double> x =
        Finite(fmt::format("{}.forces[{}].x", field, contacts[c]), it->second.x());
    absl::StatusOr<double> y =
        Finite(fmt::format("{}.forces[{}].y", field, contacts[c]), it->second.y());
    if (!x.ok()) return x.status();
    if (!y.ok()) return y.status();
    w.forces.emplace_back(*x, *y);
  }
  if (!in.sliding().empty()) {
    const std::optional<pim::ContactState> sliding = pim::StateFromName(in.sliding(), contacts);
    if (!sliding)
      return absl::InvalidArgumentError(
          fmt::format("{}.sliding {} names no contacts", field, Quote(in.sliding())));
    w.slide.contacts = *sliding;
  }
  w.margin = in.margin();
  return w;
}

}  // namespace

absl::StatusOr<v1::Simulation> SimulateWaypoints(const RecoveryMap& map,
                                                 const std::vector<pim::Waypoint>& waypoints,
                                                 const Eigen::VectorXd& limits,
                                                 const pim::StandingGoal& standing,
                                                 const Termination& stop) {
  sim::ReplayOptions options;
  options.stop = stop;
  absl::StatusOr<sim::ReplayReport> report =
      sim::Replay(map.model(), map.surface(), waypoints, limits, standing, options);
  if (!report.ok()) return report.status();
  return ToProto(*report, map.model());
}

absl::StatusOr<v1::Simulation> SimulatePlan(const RecoveryMap& map, const v1::RecoveryPlan& plan,
                                            const Termination& stop) {
  const robot::RobotModel& model = map.model();
  if (!plan.feasible()) {
    return absl::InvalidArgumentError(
        "plan.feasible is false: only a feasible plan can be replayed");
  }
  if (plan.waypoints_size() < 1) return absl::InvalidArgumentError("plan.waypoints is empty");
  if (plan.waypoints_size() > kMaxSimulatedWaypoints) {
    return absl::InvalidArgumentError(
        fmt::format("plan.waypoints has {} entries, more than the {} a replay takes",
                    plan.waypoints_size(), kMaxSimulatedWaypoints));
  }
  const std::vector<std::string> contacts = model.contact_names();
  std::vector<pim::Waypoint> waypoints;
  for (int i = 0; i < plan.waypoints_size(); ++i) {
    absl::StatusOr<pim::Waypoint> w = WaypointFromProto(plan.waypoints(i), i, model, contacts);
    if (!w.ok()) return w.status();
    waypoints.push_back(*std::move(w));
  }
  const Eigen::VectorXd& build = map.info().build_limits;
  Eigen::VectorXd limits = build;
  for (const auto& [joint, limit] : plan.torque_limits()) {
    const std::optional<int> j = model.FindJoint(joint);
    if (!j)
      return absl::InvalidArgumentError(fmt::format(
          "plan.torque_limits: robot '{}' has no joint {}", model.name(), Quote(joint)));
    if (!std::isfinite(limit) || limit < 0 || limit > build[*j] * (1 + 1e-12)) {
      return absl::InvalidArgumentError(fmt::format(
          "plan.torque_limits[{}] must be in [0, {}] Nm (the map's build limit), got {}", joint,
          build[*j], limit));
    }
    limits[*j] = limit;
  }
  absl::StatusOr<pim::StandingGoal> standing = pim::StandingFor(model);
  if (!standing.ok()) return standing.status();
  // 0 (unset, as in a plan from before the field existed): the robot's default.
  if (plan.upright_tolerance_deg() != 0.0) {
    if (!(plan.upright_tolerance_deg() > 0.0 && plan.upright_tolerance_deg() < 90.0)) {
      return absl::InvalidArgumentError(
          fmt::format("plan.upright_tolerance_deg must be in (0, 90) degrees, got {}",
                      plan.upright_tolerance_deg()));
    }
    standing->upright_tolerance = plan.upright_tolerance_deg() * std::numbers::pi / 180.0;
  }
  return SimulateWaypoints(map, waypoints, limits, *standing, stop);
}

}  // namespace foothold::server
