// The recovery plan RPC: a RecoveryQuery checked field by field, answered by
// pim::RecoveryPlanner on the cached map, every waypoint given with named points, torques and
// forces so that a client can draw or check it without the robot model.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/pim/contact_state.h"
#include "core/pim/frontier.h"
#include "core/pim/named_poses.h"
#include "core/pim/query.h"
#include "core/pim/settle.h"
#include "core/statics/margin.h"
#include "server/fmt_absl.h"
#include "server/recovery_kind.h"
#include "server/recovery_points.h"
#include "server/simulate.h"
#include "server/validate.h"

namespace foothold::server::recovery_kind {
namespace {

std::vector<std::string> ContactNames(const robot::RobotModel& model) {
  std::vector<std::string> names;
  for (const robot::ContactPoint& c : model.contacts()) names.push_back(c.name);
  return names;
}

std::string JointList(const robot::RobotModel& model) {
  std::string out;
  for (const robot::Joint& j : model.joints()) out += (out.empty() ? "" : ", ") + j.name;
  return out;
}

absl::StatusOr<Eigen::VectorXd> Configuration(std::string_view field, const v1::Configuration& c,
                                              const robot::RobotModel& model) {
  if (c.q_size() != model.num_dofs()) {
    return absl::InvalidArgumentError(fmt::format(
        "{} must have {} values (x, z, pitch, then {}), got {}", field, model.num_dofs(),
        JointList(model), c.q_size()));
  }
  Eigen::VectorXd q(model.num_dofs());
  for (int i = 0; i < c.q_size(); ++i) {
    if (!std::isfinite(c.q(i))) {
      return absl::InvalidArgumentError(fmt::format("{}[{}] must be finite, got {}", field, i, c.q(i)));
    }
    q[i] = c.q(i);
  }
  return q;
}

absl::StatusOr<Eigen::VectorXd> Limits(const v1::RecoveryQuery& query, const RecoveryMap& map) {
  const robot::RobotModel& model = *map.model;
  const Eigen::VectorXd& build = map.roadmap.info().build_limits;
  Eigen::VectorXd limits = build;
  for (const auto& [joint, limit] : query.torque_limits()) {
    std::optional<int> j = model.FindJoint(joint);
    if (!j) {
      return absl::InvalidArgumentError(fmt::format(
          "recovery.torque_limits: robot '{}' has no joint {} (joints: {})", model.name(),
          Quote(joint), JointList(model)));
    }
    if (!std::isfinite(limit) || limit <= 0) {
      return absl::InvalidArgumentError(fmt::format(
          "recovery.torque_limits[{}] must be a finite number > 0 Nm, got {}", joint, limit));
    }
    if (limit > build[*j] * (1 + 1e-12)) {
      return absl::InvalidArgumentError(fmt::format(
          "recovery.torque_limits[{}] = {} Nm is above the map's build limit {} Nm for that joint",
          joint, limit, build[*j]));
    }
    limits[*j] = limit;
  }
  return limits;
}

std::string FailureName(pim::Failure f) {
  switch (f) {
    case pim::Failure::kNone:
      return "";
    case pim::Failure::kStart:
      return "start";
    case pim::Failure::kGoal:
      return "goal";
    case pim::Failure::kNoPath:
      return "no path";
  }
  return "unknown";
}

// recovery.stability_margin and recovery.settle_tolerance, checked against the map.
absl::Status MarginAndSettle(const v1::RecoveryQuery& query, const RecoveryMap& map,
                             std::string_view map_name, pim::QueryParams& params) {
  const double build_margin = map.roadmap.info().stability_margin;
  if (query.has_stability_margin()) {
    const double m = query.stability_margin();
    if (!std::isfinite(m) || m < 0 || m > statics::kMaxMargin) {
      return absl::InvalidArgumentError(fmt::format(
          "recovery.stability_margin must be in [0, {}] m, got {}", statics::kMaxMargin, m));
    }
    if (m > build_margin + 1e-12) {
      return absl::InvalidArgumentError(fmt::format(
          "recovery.stability_margin {} m is above the build margin {} m of map {} (its poses "
          "and torque needs were recorded at that margin); build a map with a larger "
          "--stability-margin", m, build_margin, Quote(map_name)));
    }
    params.stability_margin = m;
  }
  if (query.has_settle_tolerance()) {
    const double t = query.settle_tolerance();
    if (!std::isfinite(t) || t < 0 || t > pim::kMaxSettleTolerance) {
      return absl::InvalidArgumentError(fmt::format(
          "recovery.settle_tolerance must be in [0, {}] m, got {}", pim::kMaxSettleTolerance, t));
    }
    params.settle_tolerance = t;
  }
  return absl::OkStatus();
}

void SetSettle(const pim::Settled& settled, const std::vector<std::string>& contact_names,
               const RecoveryPoints& points, v1::Settle* out) {
  out->set_state(pim::StateName(settled.state, contact_names));
  out->set_max_move(settled.max_move);
  for (std::size_t i = 0; i < settled.moves.size() && i < points.names().size(); ++i) {
    (*out->mutable_moved())[points.names()[i]] = settled.moves[i];
  }
}

void SetVec(v1::Vec2* out, const Eigen::Vector2d& v) {
  out->set_x(v.x());
  out->set_y(v.y());
}

}  // namespace

absl::StatusOr<v1::PlanResponse> Plan(const RecoveryMap& map, const v1::PlanRequest& request,
                                      std::optional<std::chrono::steady_clock::time_point> deadline) {
  if (request.query_case() != v1::PlanRequest::kRecovery) {
    return absl::InvalidArgumentError(fmt::format(
        "query must be recovery for map '{}' (a recovery map), got {}", request.map(),
        request.query_case() == v1::PlanRequest::QUERY_NOT_SET ? "no query" : "another kind"));
  }
  const v1::RecoveryQuery& query = request.recovery();
  const robot::RobotModel& model = *map.model;
  const geometry::Surface& ground = *map.surface;

  Eigen::VectorXd start;
  switch (query.start_case()) {
    case v1::RecoveryQuery::kStartNamed: {
      absl::StatusOr<Eigen::VectorXd> q = pim::NamedPose(model, ground, query.start_named());
      if (!q.ok()) {
        std::string names;
        for (const std::string& n : pim::PoseNames()) names += (names.empty() ? "" : ", ") + n;
        return absl::Status(q.status().code(),
                            fmt::format("recovery.start_named {}: {} (named poses: {})",
                                        Quote(query.start_named()), q.status().message(), names));
      }
      start = *q;
      break;
    }
    case v1::RecoveryQuery::kStartQ: {
      absl::StatusOr<Eigen::VectorXd> q = Configuration("recovery.start_q.q", query.start_q(), model);
      if (!q.ok()) return q.status();
      start = *q;
      break;
    }
    case v1::RecoveryQuery::START_NOT_SET:
      return absl::InvalidArgumentError("recovery.start is missing (start_named or start_q)");
  }
  std::optional<Eigen::VectorXd> goal;
  if (query.has_goal_q()) {
    absl::StatusOr<Eigen::VectorXd> q = Configuration("recovery.goal_q.q", query.goal_q(), model);
    if (!q.ok()) return q.status();
    goal = *q;
  }
  absl::StatusOr<Eigen::VectorXd> limits = Limits(query, map);
  if (!limits.ok()) return limits.status();
  pim::QueryParams params;
  params.limits = *limits;
  if (query.has_resolution()) {
    const double r = query.resolution();
    if (!std::isfinite(r) || r < 0.001 || r > 1.0) {
      return absl::InvalidArgumentError(
          fmt::format("recovery.resolution must be in [0.001, 1] m, got {}", r));
    }
    params.resolution = r;
  }
  params.deadline = deadline;
  if (absl::Status tolerances = MarginAndSettle(query, map, request.map(), params); !tolerances.ok()) return tolerances;
  absl::StatusOr<pim::StandingGoal> standing = pim::StandingFor(model);
  if (!standing.ok()) {
    return absl::FailedPreconditionError(fmt::format(
        "robot '{}' has no standing goal: {}", model.name(), standing.status().message()));
  }
  if (query.has_upright_tolerance_deg()) {
    const double deg = query.upright_tolerance_deg();
    if (!std::isfinite(deg) || deg <= 0 || deg >= 90) {
      return absl::InvalidArgumentError(
          fmt::format("recovery.upright_tolerance_deg must be in (0, 90), got {}", deg));
    }
    standing->upright_tolerance = deg * std::numbers::pi / 180.0;
  }
  const pim::RecoveryPlanner planner(map.roadmap, model, ground);
  absl::StatusOr<pim::RecoveryPlan> plan = planner.Plan(start, goal, *standing, params);
  if (!plan.ok()) return plan.status();
  if (plan->failure == pim::Failure::kNoPath) {
    // Say which weak joints stop it (a few more queries, only on this answer; past the
    // deadline the answer goes without).
    absl::StatusOr<std::vector<int>> blocking =
        pim::BlockingJoints(planner, map.roadmap.info().build_limits, start, goal, *standing, params);
    std::vector<std::string> names;
    if (blocking.ok()) {
      for (int j : *blocking) names.push_back(model.joints()[j].name);
    }
    if (!names.empty()) {
      plan->reason += fmt::format("; with {} at the build limit it would plan", fmt::join(names, " or "));
    }
  }

  const std::vector<std::string> contact_names = ContactNames(model);
  const RecoveryPoints points(model);
  v1::PlanResponse response;
  v1::RecoveryPlan* out = response.mutable_recovery();
  out->set_feasible(plan->feasible);
  out->set_failure(FailureName(plan->failure));
  out->set_reason(plan->reason);
  out->set_contact_changes(plan->contact_changes);
  for (pim::ContactState s : plan->states) out->add_states(pim::StateName(s, contact_names));
  out->set_length(plan->length);
  for (int j = 0; j < model.num_joints(); ++j) {
    const std::string& name = model.joints()[j].name;
    (*out->mutable_torque_limits())[name] = (*limits)[j];
    if (plan->peak_ratio.size() == model.num_joints()) {
      (*out->mutable_peak_ratio())[name] = plan->peak_ratio[j];
    }
  }
  for (const pim::Waypoint& w : plan->waypoints) {
    v1::RecoveryWaypoint* wp = out->add_waypoints();
    for (int i = 0; i < w.q.size(); ++i) wp->add_q(w.q[i]);
    wp->set_state(pim::StateName(w.state, contact_names));
    for (std::size_t c = 0; c < w.contacts.size(); ++c) {
      const std::string& name = contact_names[w.contacts[c]];
      wp->add_contacts(name);
      if (c < w.forces.size()) SetVec(&(*wp->mutable_forces())[name], w.forces[c]);
    }
    points.Fill(w.q, wp->mutable_points());
    for (int j = 0; j < model.num_joints() && j < w.torque.size(); ++j) {
      (*wp->mutable_tau())[model.joints()[j].name] = w.torque[j];
    }
    wp->set_torque_ratio(w.torque_ratio);
    wp->set_margin(w.margin);
    if (w.slide.contacts != 0) wp->set_sliding(pim::StateName(w.slide.contacts, contact_names));
  }
  out->set_stability_margin(plan->stability_margin);
  out->set_upright_tolerance_deg(standing->upright_tolerance * 180.0 / std::numbers::pi);
  if (query.simulate() && plan->feasible) {
    absl::StatusOr<v1::Simulation> simulation = SimulateWaypoints(map, plan->waypoints, *limits, *standing, ReplayStop{deadline, nullptr});
    if (!simulation.ok()) return simulation.status();
    *out->mutable_simulation() = *std::move(simulation);
  }
  if (plan->feasible) out->set_min_margin(plan->min_margin);
  if (plan->start_settle.rests) SetSettle(plan->start_settle, contact_names, points, out->mutable_start_settle());
  if (plan->goal_settle && plan->goal_settle->rests) {
    SetSettle(*plan->goal_settle, contact_names, points, out->mutable_goal_settle());
  }
  return response;
}

}  // namespace foothold::server::recovery_kind
