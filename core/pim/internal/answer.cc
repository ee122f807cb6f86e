#include "core/pim/internal/answer.h"

#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "absl/strings/cord.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "core/pim/internal/frontier.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/settle.h"
#include "core/statics/margin.h"
#include "text/quote.h"

namespace foothold::pim {
namespace {

constexpr char kFieldPayload[] = "foothold.pim.RecoveryQuery.field";

// An InvalidArgument whose message is `field` then `what` (which brings its own separator),
// marked so that IsQueryFieldError knows it.
absl::Status FieldError(const std::string& field, const std::string& what) {
  absl::Status s = absl::InvalidArgumentError(absl::StrCat(field, what));
  s.SetPayload(kFieldPayload, absl::Cord(field));
  return s;
}

std::string JointList(const robot::RobotModel& model) {
  std::vector<std::string> names;
  for (const robot::Joint& j : model.joints()) names.push_back(j.name);
  return absl::StrJoin(names, ", ");
}

absl::Status CheckConfiguration(const std::string& field, const Eigen::VectorXd& q,
                                const robot::RobotModel& model) {
  if (q.size() != model.num_dofs()) {
    return FieldError(field, absl::StrFormat(" must have %d values (x, z, pitch, then %s), got %d",
                                             model.num_dofs(), JointList(model), q.size()));
  }
  for (int i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q[i])) {
      return FieldError(absl::StrCat(field, "[", i, "]"),
                        absl::StrCat(" must be finite, got ", q[i]));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<Eigen::VectorXd> Start(const RecoveryQuery& query, const robot::RobotModel& model,
                                      const geometry::Surface& ground) {
  if (const auto* q = std::get_if<Eigen::VectorXd>(&query.start)) {
    if (absl::Status s = CheckConfiguration("start_q", *q, model); !s.ok()) return s;
    return *q;
  }
  const std::string& name = std::get<std::string>(query.start);
  absl::StatusOr<Eigen::VectorXd> q = NamedPose(model, ground, name);
  if (q.ok()) return q;
  if (q.status().code() != absl::StatusCode::kInvalidArgument) {
    return absl::Status(q.status().code(),
                        absl::StrCat("start_named ", QuoteText(name), ": ", q.status().message()));
  }
  return FieldError("start_named",
                    absl::StrCat(" ", QuoteText(name), ": ", q.status().message(),
                                 " (named poses: ", absl::StrJoin(PoseNames(), ", "), ")"));
}

absl::StatusOr<Eigen::VectorXd> Limits(const RecoveryQuery& query, const Roadmap& map,
                                       const robot::RobotModel& model) {
  const Eigen::VectorXd& build = map.info().build_limits;
  Eigen::VectorXd limits = build;
  for (const auto& [joint, limit] : query.torque_limits) {
    const std::optional<int> j = model.FindJoint(joint);
    if (!j) {
      return FieldError("torque_limits",
                        absl::StrFormat(": robot '%s' has no joint %s (joints: %s)", model.name(),
                                        QuoteText(joint), JointList(model)));
    }
    const std::string field = absl::StrCat("torque_limits[", joint, "]");
    if (!std::isfinite(limit) || limit <= 0) {
      return FieldError(field, absl::StrCat(" must be a finite number > 0 Nm, got ", limit));
    }
    if (limit > build[*j] * (1 + 1e-12)) {
      return FieldError(
          field, absl::StrFormat(" = %g Nm is above the map's build limit %g Nm for that joint",
                                 limit, build[*j]));
    }
    limits[*j] = limit;
  }
  return limits;
}

// resolution, stability_margin and settle_tolerance into the planner's parameters.
absl::Status Tolerances(const RecoveryQuery& query, const Roadmap& map, QueryParams& params) {
  if (query.resolution) {
    const double r = *query.resolution;
    if (!std::isfinite(r) || r < 0.001 || r > 1.0) {
      return FieldError("resolution", absl::StrCat(" must be in [0.001, 1] m, got ", r));
    }
    params.resolution = r;
  }
  const double build_margin = map.info().stability_margin;
  if (query.stability_margin) {
    const double m = *query.stability_margin;
    if (!std::isfinite(m) || m < 0 || m > statics::kMaxMargin) {
      return FieldError("stability_margin",
                        absl::StrFormat(" must be in [0, %g] m, got %g", statics::kMaxMargin, m));
    }
    if (m > build_margin + 1e-12) {
      return FieldError(
          "stability_margin",
          absl::StrFormat(" %g m is above the map's build margin %g m (its poses and torque "
                          "needs were recorded at that margin); build a map with a larger "
                          "--stability-margin",
                          m, build_margin));
    }
    params.stability_margin = m;
  }
  if (query.settle_tolerance) {
    const double t = *query.settle_tolerance;
    if (!std::isfinite(t) || t < 0 || t > kMaxSettleTolerance) {
      return FieldError("settle_tolerance",
                        absl::StrFormat(" must be in [0, %g] m, got %g", kMaxSettleTolerance, t));
    }
    params.settle_tolerance = t;
  }
  return absl::OkStatus();
}

absl::StatusOr<StandingGoal> Standing(const RecoveryQuery& query, const robot::RobotModel& model) {
  absl::StatusOr<StandingGoal> standing = StandingFor(model);
  if (!standing.ok()) {
    return absl::FailedPreconditionError(absl::StrFormat(
        "robot '%s' has no standing goal: %s", model.name(), standing.status().message()));
  }
  if (query.upright_tolerance_deg) {
    const double deg = *query.upright_tolerance_deg;
    if (!std::isfinite(deg) || deg <= 0 || deg >= 90) {
      return FieldError("upright_tolerance_deg", absl::StrCat(" must be in (0, 90), got ", deg));
    }
    standing->upright_tolerance = deg * std::numbers::pi / 180.0;
  }
  return standing;
}

}  // namespace

absl::StatusOr<RecoveryAnswer> AnswerRecoveryQuery(const Roadmap& map,
                                                   const robot::RobotModel& model,
                                                   const geometry::Surface& ground,
                                                   const RecoveryQuery& query) {
  absl::StatusOr<Eigen::VectorXd> start = Start(query, model, ground);
  if (!start.ok()) return start.status();
  if (query.goal) {
    if (absl::Status s = CheckConfiguration("goal_q", *query.goal, model); !s.ok()) return s;
  }
  RecoveryAnswer answer;
  absl::StatusOr<Eigen::VectorXd> limits = Limits(query, map, model);
  if (!limits.ok()) return limits.status();
  answer.limits = *limits;
  QueryParams params;
  params.limits = answer.limits;
  params.stop = query.stop;
  if (absl::Status s = Tolerances(query, map, params); !s.ok()) return s;
  absl::StatusOr<StandingGoal> standing = Standing(query, model);
  if (!standing.ok()) return standing.status();
  answer.standing = *standing;

  const RecoveryPlanner planner(map, model, ground);
  absl::StatusOr<RecoveryPlan> plan = planner.Plan(*start, query.goal, answer.standing, params);
  if (!plan.ok()) return plan.status();
  answer.plan = *std::move(plan);
  if (answer.plan.failure == Failure::kNoPath) {
    // Which weak joints stop it: a few more queries, only on this answer; once `stop` says
    // stop the answer goes without.
    absl::StatusOr<std::vector<int>> blocking = BlockingJoints(
        planner, map.info().build_limits, *start, query.goal, answer.standing, params);
    if (blocking.ok()) answer.blocking_joints = *blocking;
    std::vector<std::string> names;
    for (int j : answer.blocking_joints) names.push_back(model.joints()[j].name);
    if (!names.empty()) {
      absl::StrAppend(&answer.plan.reason, "; with ", absl::StrJoin(names, " or "),
                      " at the build limit it would plan");
    }
  }
  return answer;
}

bool IsQueryFieldError(const absl::Status& status) {
  return status.code() == absl::StatusCode::kInvalidArgument &&
         status.GetPayload(kFieldPayload).has_value();
}

}  // namespace foothold::pim
