// The recovery plan RPC: a RecoveryQuery checked field by field, answered by
// the cached pim::RecoveryMap, every waypoint given with named points, torques and
// forces so that a client can draw or check it without the robot model.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "core/pim/contact_state.h"
#include "core/pim/recovery_map.h"
#include "core/pim/recovery_query.h"
#include "core/statics/margin.h"
#include "server/fmt_absl.h"
#include "server/recovery_kind.h"
#include "server/recovery_points.h"
#include "server/simulate.h"
#include "server/validate.h"

namespace foothold::server::recovery_kind {
namespace {

// The proto's query as the core states it; a configuration keeps its values as sent (the core
// checks them and names the field).
pim::RecoveryQuery CoreQuery(const v1::RecoveryQuery& query, const Termination& stop) {
  pim::RecoveryQuery out;
  auto vector = [](const v1::Configuration& c) {
    Eigen::VectorXd q(c.q_size());
    for (int i = 0; i < c.q_size(); ++i) q[i] = c.q(i);
    return q;
  };
  if (query.start_case() == v1::RecoveryQuery::kStartQ) {
    out.start = vector(query.start_q());
  } else {
    out.start = query.start_named();
  }
  if (query.has_goal_q()) out.goal = vector(query.goal_q());
  for (const auto& [joint, limit] : query.torque_limits()) out.torque_limits[joint] = limit;
  if (query.has_resolution()) out.resolution = query.resolution();
  if (query.has_upright_tolerance_deg()) out.upright_tolerance_deg = query.upright_tolerance_deg();
  if (query.has_stability_margin()) out.stability_margin = query.stability_margin();
  if (query.has_settle_tolerance()) out.settle_tolerance = query.settle_tolerance();
  out.stop = stop;
  return out;
}

v1::RecoveryFailure FailureKind(pim::Failure f) {
  switch (f) {
    case pim::Failure::kNone:
      return v1::RECOVERY_FAILURE_NONE;
    case pim::Failure::kStart:
      return v1::RECOVERY_FAILURE_START;
    case pim::Failure::kGoal:
      return v1::RECOVERY_FAILURE_GOAL;
    case pim::Failure::kNoPath:
      return v1::RECOVERY_FAILURE_NO_PATH;
  }
  return v1::RECOVERY_FAILURE_NONE;
}

// The deprecated RecoveryPlan.failure, for clients that predate failure_kind.
std::string LegacyFailureName(pim::Failure f) {
  static const char* kNames[] = {"", "start", "goal", "no path"};
  return kNames[static_cast<int>(f)];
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

// The answer on the wire: every waypoint with named points, torques, forces and its margin.
v1::PlanResponse ToProto(const pim::RecoveryAnswer& answer, const robot::RobotModel& model) {
  const pim::RecoveryPlan* plan = &answer.plan;
  const Eigen::VectorXd* limits = &answer.limits;
  const pim::StandingGoal* standing = &answer.standing;

  const std::vector<std::string> contact_names = model.contact_names();
  const RecoveryPoints points(model);
  v1::PlanResponse response;
  v1::RecoveryPlan* out = response.mutable_recovery();
  out->set_feasible(plan->feasible);
  out->set_failure_kind(FailureKind(plan->failure));
  // The deprecated field, still filled for older clients (its accessors are marked deprecated).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  out->set_failure(LegacyFailureName(plan->failure));
#pragma GCC diagnostic pop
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
  if (plan->feasible) out->set_min_margin(plan->min_margin);
  if (plan->start_settle.rests)
    SetSettle(plan->start_settle, contact_names, points, out->mutable_start_settle());
  if (plan->goal_settle && plan->goal_settle->rests) {
    SetSettle(*plan->goal_settle, contact_names, points, out->mutable_goal_settle());
  }
  return response;
}

// The core's error on the wire: a field error names the field of `recovery`.
absl::Status WireError(const absl::Status& status, const v1::PlanRequest& request) {
  if (!pim::IsQueryFieldError(status)) return status;
  std::string message = "recovery." + std::string(status.message());
  if (request.recovery().has_stability_margin() &&
      message.find("build margin") != std::string::npos) {
    message += fmt::format(" (map {})", Quote(request.map()));
  }
  return absl::InvalidArgumentError(message);
}

void SetGrowth(const GrownPlan& grown, const robot::RobotModel& model, v1::MapGrowth* out) {
  const pim::RecoveryGrowth& g = grown.growth;
  out->set_tried(g.tried);
  out->set_grew(g.grew);
  out->set_stored(grown.stored);
  if (g.tried) out->set_state(pim::StateName(g.state, model.contact_names()));
  out->set_vertices_added(g.vertices_added);
  out->set_edges_added(g.edges_added);
  out->set_reason(!grown.reason.empty() ? grown.reason : g.reason);
}

}  // namespace

absl::StatusOr<v1::PlanResponse> Plan(const RecoveryMap& map, const v1::PlanRequest& request,
                                      const Termination& stop, const GrowHook& grow) {
  if (request.query_case() != v1::PlanRequest::kRecovery) {
    return absl::InvalidArgumentError(fmt::format(
        "query must be recovery for map '{}' (a recovery map), got {}", request.map(),
        request.query_case() == v1::PlanRequest::QUERY_NOT_SET ? "no query" : "another kind"));
  }
  const v1::RecoveryQuery& query = request.recovery();
  if (query.start_case() == v1::RecoveryQuery::START_NOT_SET) {
    return absl::InvalidArgumentError("recovery.start is missing (start_named or start_q)");
  }
  const pim::RecoveryQuery core = CoreQuery(query, stop);
  absl::StatusOr<pim::RecoveryAnswer> answer = map.Plan(core);
  if (!answer.ok()) return WireError(answer.status(), request);
  const bool may_grow = query.has_grow() ? query.grow() : grow.default_on;
  const RecoveryMap* planned_on = &map;
  int64_t version = grow.version;
  std::optional<GrownPlan> grown;
  if (may_grow && pim::GrowthCouldHelp(answer->plan)) {
    if (!grow.refused.empty() || !grow.grow) {
      grown = GrownPlan{.version = version,
                        .reason = grow.refused.empty() ? "maps do not grow here" : grow.refused};
    } else {
      absl::StatusOr<GrownPlan> g = grow.grow(core, *std::move(answer));
      if (!g.ok()) return WireError(g.status(), request);
      grown = *std::move(g);
      answer = std::move(grown->answer);
      if (grown->map) planned_on = &*grown->map;
      version = grown->version;
    }
  }
  // A plan densified to 1 mm has thousands of waypoints: not written for a call that is over.
  if (stop.ShouldStop()) return stop.Status("recovery plan");
  v1::PlanResponse response = ToProto(*answer, planned_on->model());
  v1::RecoveryPlan* out = response.mutable_recovery();
  out->set_map_version(version);
  if (grown) SetGrowth(*grown, planned_on->model(), out->mutable_growth());
  if (query.simulate() && answer->plan.feasible) {
    absl::StatusOr<v1::Simulation> simulation = SimulateWaypoints(
        *planned_on, answer->plan.waypoints, answer->limits, answer->standing, stop);
    if (!simulation.ok()) return simulation.status();
    *out->mutable_simulation() = *std::move(simulation);
  }
  return response;
}

}  // namespace foothold::server::recovery_kind
