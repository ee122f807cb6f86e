#include "core/pim/internal/frontier.h"

#include <cmath>

namespace foothold::pim {

absl::StatusOr<UniformFrontier> FindUniformFrontier(
    const RecoveryPlanner& planner, const Eigen::VectorXd& build_limits,
    const Eigen::VectorXd& start, const std::optional<Eigen::VectorXd>& goal_configuration,
    const StandingGoal& standing, const QueryParams& params, double tolerance) {
  if (!(tolerance > 0.0) || tolerance >= 1.0) {
    return absl::InvalidArgumentError("frontier tolerance must be in (0, 1)");
  }
  UniformFrontier out;
  auto plan_at = [&](double c) -> absl::StatusOr<RecoveryPlan> {
    QueryParams p = params;
    p.limits = c * build_limits;
    ++out.probes;
    return planner.Plan(start, goal_configuration, standing, p);
  };
  absl::StatusOr<RecoveryPlan> full = plan_at(1.0);
  if (!full.ok()) return full.status();
  if (!full->feasible) {
    out.at = *std::move(full);
    return out;
  }
  // Invariant: a plan at `hi`, none at `lo`.
  double lo = 0.0, hi = 1.0;
  RecoveryPlan best = *std::move(full), worse;
  worse.reason = "no plan with every limit at zero";
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    absl::StatusOr<RecoveryPlan> p = plan_at(mid);
    if (!p.ok()) return p.status();
    if (p->feasible) {
      hi = mid;
      best = *std::move(p);
    } else {
      lo = mid;
      worse = *std::move(p);
    }
  }
  out.exists = true;
  out.fraction = hi;
  out.limits = hi * build_limits;
  out.at = std::move(best);
  out.below = std::move(worse);
  const PoseChecker poses(planner.model(), planner.surface(), out.limits, out.at.stability_margin);
  out.bottleneck_ratio = -1.0;
  for (int i = 0; i < static_cast<int>(out.at.waypoints.size()); ++i) {
    const Waypoint& w = out.at.waypoints[i];
    const statics::EquilibriumResult end = poses.HardestEnd(w.q, w.state, out.limits, w.slide);
    if (end.max_torque_ratio > out.bottleneck_ratio) {
      out.bottleneck_ratio = end.max_torque_ratio;
      out.bottleneck_waypoint = i;
      out.bottleneck_joint = end.limiting_joint;
    }
  }
  return out;
}

absl::StatusOr<std::vector<int>> BlockingJoints(
    const RecoveryPlanner& planner, const Eigen::VectorXd& build_limits,
    const Eigen::VectorXd& start, const std::optional<Eigen::VectorXd>& goal_configuration,
    const StandingGoal& standing, const QueryParams& params) {
  const Eigen::VectorXd limits = params.limits.size() == 0 ? build_limits : params.limits;
  std::vector<int> blocking;
  for (int j = 0; j < limits.size(); ++j) {
    if (limits[j] >= build_limits[j]) continue;
    QueryParams p = params;
    p.limits = limits;
    p.limits[j] = build_limits[j];
    absl::StatusOr<RecoveryPlan> plan = planner.Plan(start, goal_configuration, standing, p);
    if (!plan.ok()) return plan.status();
    if (plan->feasible) blocking.push_back(j);
  }
  return blocking;
}

}  // namespace foothold::pim
