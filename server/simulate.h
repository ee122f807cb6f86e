// Replaying recovery plans in MuJoCo for the service (the Plan RPC's `simulate` and the
// Simulate RPC): the wire's plan to the simulator's waypoints, the simulator's report back to
// the wire. Runs on the calling thread (a planning thread); thread-safe.
#ifndef FOOTHOLD_SERVER_SIMULATE_H_
#define FOOTHOLD_SERVER_SIMULATE_H_

#include <Eigen/Core>
#include <chrono>
#include <functional>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/pim/recovery_query.h"
#include "foothold/v1/planner.pb.h"
#include "server/any_map.h"

namespace foothold::server {

// When a replay must stop: DEADLINE_EXCEEDED past `deadline`, CANCELLED once `cancelled`
// says so (both optional; polled every 0.1 simulated s).
struct ReplayStop {
  std::optional<std::chrono::steady_clock::time_point> deadline;
  std::function<bool()> cancelled;
};

// Replays `waypoints` of `map`'s robot on its ground under `limits`, judged by `standing`.
absl::StatusOr<v1::Simulation> SimulateWaypoints(const RecoveryMap& map,
                                                 const std::vector<pim::Waypoint>& waypoints,
                                                 const Eigen::VectorXd& limits,
                                                 const pim::StandingGoal& standing,
                                                 const ReplayStop& stop = {});

// A plan as the wire carries it, replayed on `map`. INVALID_ARGUMENT naming the field for a
// plan that is not feasible or does not fit the map's robot (sizes, joint and contact names,
// non-finite numbers, limits above the map's build limits, an upright tolerance outside
// (0, 90) degrees, more than kMaxSimulatedWaypoints waypoints or a replay longer than an hour).
inline constexpr int kMaxSimulatedWaypoints = 20000;
absl::StatusOr<v1::Simulation> SimulatePlan(const RecoveryMap& map, const v1::RecoveryPlan& plan,
                                            const ReplayStop& stop = {});

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_SIMULATE_H_
