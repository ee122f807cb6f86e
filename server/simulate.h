// Replaying recovery plans in MuJoCo for the service (the Plan RPC's `simulate` and the
// Simulate RPC): the wire's plan to the simulator's waypoints, the simulator's report back to
// the wire. Runs on the calling thread (a planning thread); thread-safe.
#ifndef FOOTHOLD_SERVER_SIMULATE_H_
#define FOOTHOLD_SERVER_SIMULATE_H_

#include <Eigen/Core>
#include <vector>

#include "absl/status/statusor.h"
#include "core/common/termination.h"
#include "core/pim/recovery_query.h"
#include "foothold/v1/planner.pb.h"
#include "server/any_map.h"

namespace foothold::server {

// Replays `waypoints` of `map`'s robot on its ground under `limits`, judged by `standing`.
// `stop` (the caller's deadline and cancellation) is polled every 16 engine steps and ends the
// replay with its status; it must outlive the call.
absl::StatusOr<v1::Simulation> SimulateWaypoints(const RecoveryMap& map,
                                                 const std::vector<pim::Waypoint>& waypoints,
                                                 const Eigen::VectorXd& limits,
                                                 const pim::StandingGoal& standing,
                                                 const Termination& stop = Termination::Never());

// A plan as the wire carries it, replayed on `map`. INVALID_ARGUMENT naming the field for a
// plan that is not feasible or does not fit the map's robot (sizes, joint and contact names,
// non-finite numbers, limits above the map's build limits, an upright tolerance outside
// (0, 90) degrees, more than kMaxSimulatedWaypoints waypoints or a replay longer than an hour).
inline constexpr int kMaxSimulatedWaypoints = 20000;
absl::StatusOr<v1::Simulation> SimulatePlan(const RecoveryMap& map, const v1::RecoveryPlan& plan,
                                            const Termination& stop = Termination::Never());

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_SIMULATE_H_
