// The lowest uniform torque limit at which a map plans a recovery (issue 5's "frontier"): the
// answer to "how weak can every motor be and the robot still get up from here?".
//
// Uniform limits are the build limits scaled by one factor c. A pose feasible under c is feasible
// under every larger c, so the map's feasible set grows with c and the frontier is found by
// bisection on the planner itself (every probe is a full query: steering, masked search,
// densification, exact statics). At the frontier the plan's most loaded waypoint needs its full
// limit on one joint to hold the margin: that pose is the bottleneck, and every path of the map
// below the frontier passes a pose that needs more.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_FRONTIER_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_FRONTIER_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/pim/internal/query.h"

namespace foothold::pim {

struct UniformFrontier {
  bool exists = false;     // false: no plan even at the build limits (`at` says why)
  double fraction = 1.0;   // c: the lowest factor of the build limits found to plan
  Eigen::VectorXd limits;  // c x build limits, per joint (Nm)
  RecoveryPlan at;         // the plan at `limits`
  RecoveryPlan below;      // the answer at (c - tolerance) x build limits: infeasible
  // The waypoint of `at` that asks the most of the limits to hold the plan's stability
  // margin (its hardest margin end, PoseChecker::HardestEnd), that end's most loaded joint
  // and its min-max torque ratio under `limits` (near 1 at the frontier).
  int bottleneck_waypoint = -1;
  int bottleneck_joint = -1;
  double bottleneck_ratio = 0.0;
  int probes = 0;  // queries run
};

// Bisection on c in [0, 1] to within `tolerance` (a fraction of the build limits). `params`
// gives everything but the limits.
absl::StatusOr<UniformFrontier> FindUniformFrontier(
    const RecoveryPlanner& planner, const Eigen::VectorXd& build_limits,
    const Eigen::VectorXd& start, const std::optional<Eigen::VectorXd>& goal_configuration,
    const StandingGoal& standing, const QueryParams& params, double tolerance = 0.0025);

// Which joints block a "no path" answer: those that, raised alone to their build limit (the
// others as asked), let the map plan. An operator replanning after a motor failure reads it as
// "the hip is what stops it". At most one query per joint below its build limit.
absl::StatusOr<std::vector<int>> BlockingJoints(
    const RecoveryPlanner& planner, const Eigen::VectorXd& build_limits,
    const Eigen::VectorXd& start, const std::optional<Eigen::VectorXd>& goal_configuration,
    const StandingGoal& standing, const QueryParams& params);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_FRONTIER_H_
