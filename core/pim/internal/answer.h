// Answering a RecoveryQuery on a map (RecoveryMap::Plan's work): the query checked field by
// field, translated into the planner's terms (query.h) and planned.
//
// Thread-safety: AnswerRecoveryQuery only reads the map, the model and the ground; many threads
// may answer queries on one map at once.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_ANSWER_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_ANSWER_H_

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/pim/internal/roadmap.h"
#include "core/pim/recovery_query.h"
#include "core/robot/model.h"

namespace foothold::pim {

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

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_ANSWER_H_
