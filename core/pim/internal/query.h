// The recovery query (thesis 3.3 and 4.3): from a start configuration to a goal, under per-joint
// torque limits no higher than the map's build limits.
//
//  1. Steer the start onto the map: within its own contact state (slide its free contacts one
//     by one onto a vertex's placement, then change posture at fixed contacts), or, failing
//     that, after breaking one of its contacts (thesis 3.3).
//  2. The goal is "standing" (a predicate on vertices) or a configuration, steered likewise.
//  3. Search the masked map (Dijkstra): vertices and edges the mask rules out are skipped, those
//     its summaries cannot decide are re-solved exactly (torque_need.h). Edge cost: the most any
//     designated point travels (m) + `contact_change_cost` per contact made or broken +
//     `effort_weight` x travel x the edge's worst torque ratio under the mask.
//  4. The motion is densified so that no designated point moves more than `resolution` between
//     waypoints; every inserted pose is checked under the query's limits (an edge that fails at
//     the finer resolution is dropped and the search repeated), and every waypoint carries its
//     contact state, joint torques and contact forces.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_QUERY_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_QUERY_H_

#include <Eigen/Core>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/common/termination.h"
#include "core/geometry/surface.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/roadmap.h"
#include "core/pim/internal/settle.h"
#include "core/pim/internal/standing.h"
#include "core/pim/recovery_query.h"
#include "core/robot/model.h"

namespace foothold::pim {

struct QueryParams {
  Eigen::VectorXd limits;            // per joint, Nm; empty: the build limits
  double resolution = 0.02;          // m
  double contact_change_cost = 0.1;  // m of travel a contact change is worth
  double effort_weight = 0.2;
  // Vertices tried when steering a pose onto the map, nearest first. 8 was too few on curved
  // ground (curled on a 4 m valley needs more). A start none reaches is answered in 43-61 ms
  // on the curved map (11-37 ms with 8): about 1.5 ms a candidate.
  int steer_candidates = 32;
  // Polled between steps; once it says stop the query ends with its status (DEADLINE_EXCEEDED
  // or CANCELLED), never with an answer.
  Termination stop;
  // Every waypoint, the start and the standing goal included, must hold this stability margin
  // (m, core/statics/margin.h); unset: the map's build margin. Above it is INVALID_ARGUMENT:
  // the map's poses and needs were recorded at the build margin.
  std::optional<double> stability_margin;
  // A start or goal configuration whose contacts lie within this distance of the ground is
  // settled onto it (settle.h); unset: kDefaultSettleTolerance (0.02 m), 0: it must rest as
  // given.
  std::optional<double> settle_tolerance;
};

class RecoveryPlanner {
 public:
  // All three must outlive the planner.
  RecoveryPlanner(const Roadmap& map, const robot::RobotModel& model,
                  const geometry::Surface& surface);

  // `start` and a goal configuration are settled onto the ground first (settle.h); the plan
  // starts from the settled start and ends at the settled goal.
  absl::StatusOr<RecoveryPlan> Plan(const Eigen::VectorXd& start,
                                    const std::optional<Eigen::VectorXd>& goal_configuration,
                                    const StandingGoal& standing, const QueryParams& params) const;

  // Whether vertex v satisfies the standing predicate (pose only; the mask is separate).
  bool IsStanding(int v, const StandingGoal& standing) const;

  const Roadmap& map() const { return *map_; }
  const robot::RobotModel& model() const { return *model_; }
  const geometry::Surface& surface() const { return *surface_; }

 private:
  const Roadmap* map_;
  const robot::RobotModel* model_;
  const geometry::Surface* surface_;
};

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_QUERY_H_
