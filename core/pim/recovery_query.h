// A recovery query as a user states it (a named fallen pose or a configuration, standing or a
// goal configuration, limits by joint name, tolerances in the units people use) and its answer
// with the explanation of a "no path". The service and the tools translate to and from these;
// the checks and the planning live here, once.
//
// Thread-safety: AnswerRecoveryQuery only reads the map, the model and the ground; many threads
// may answer queries on one map at once.
#ifndef FOOTHOLD_CORE_PIM_RECOVERY_QUERY_H_
#define FOOTHOLD_CORE_PIM_RECOVERY_QUERY_H_

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "absl/status/statusor.h"
#include "core/common/termination.h"
#include "core/geometry/surface.h"
#include "core/pim/query.h"
#include "core/pim/roadmap.h"
#include "core/pim/standing.h"
#include "core/robot/model.h"

namespace foothold::pim {

struct RecoveryQuery {
  // A named fallen pose (PoseNames(): prone, supine, curled) or a configuration (base x, z,
  // pitch, then the joints in the model's order; radians).
  std::variant<std::string, Eigen::VectorXd> start;
  // A goal configuration; unset: standing (StandingFor the robot).
  std::optional<Eigen::VectorXd> goal;
  // Nm by joint name, each in (0, build limit]; joints not named keep the map's build limit.
  std::map<std::string, double> torque_limits;
  std::optional<double> resolution;             // m, in [0.001, 1]; unset 0.02
  std::optional<double> upright_tolerance_deg;  // in (0, 90); unset: the robot's standing goal's
  std::optional<double> stability_margin;  // m, in [0, the map's build margin]; unset: the build's
  std::optional<double> settle_tolerance;  // m, in [0, kMaxSettleTolerance]; unset 0.02
  Termination stop;  // when to give up: the deadline, the caller's cancel (termination.h)
};

struct RecoveryAnswer {
  RecoveryPlan plan;       // a "no path" reason says which weak joints block it, if any do
  Eigen::VectorXd limits;  // per joint, Nm: what the plan was made under
  StandingGoal standing;   // what the end was judged by
  std::vector<int> blocking_joints;  // on "no path": joints that at their build limit would plan
};

// The query checked field by field against the map and the robot: InvalidArgument naming the
// field ("start_named", "start_q[2]", "goal_q", "torque_limits[elbow]", "resolution",
// "upright_tolerance_deg", "stability_margin", "settle_tolerance"), FailedPrecondition when
// the robot has no standing goal. On success the answer; DeadlineExceeded or Cancelled once
// `stop` says stop; the planner's errors (a start or goal that cannot be settled) as they are.
// Preconditions: `map` was built for `model` on `ground`.
absl::StatusOr<RecoveryAnswer> AnswerRecoveryQuery(const Roadmap& map,
                                                   const robot::RobotModel& model,
                                                   const geometry::Surface& ground,
                                                   const RecoveryQuery& query);

// The field a check failed on starts the message of every InvalidArgument AnswerRecoveryQuery
// returns for a bad query (not for the planner's own errors): callers that nest the query in a
// message of theirs prefix it (the service writes "recovery.torque_limits[elbow] ...").
bool IsQueryFieldError(const absl::Status& status);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_RECOVERY_QUERY_H_
