// The checks at Replay's boundary: every field of the input, each error naming it.
#ifndef FOOTHOLD_SIM_REPLAY_INPUT_H_
#define FOOTHOLD_SIM_REPLAY_INPUT_H_

#include <Eigen/Core>
#include <vector>

#include "absl/status/status.h"
#include "core/geometry/surface.h"
#include "core/pim/recovery_query.h"
#include "core/robot/model.h"
#include "sim/replay.h"

namespace foothold::sim {

// The longest replay accepted (simulated seconds): a plan longer than this is not a recovery.
inline constexpr double kMaxReplaySeconds = 3600.0;

absl::Status CheckReplayInput(const robot::RobotModel& model, const geometry::Surface& ground,
                              const std::vector<pim::Waypoint>& waypoints,
                              const Eigen::VectorXd& torque_limits,
                              const pim::StandingGoal& standing, const ReplayOptions& options);

}  // namespace foothold::sim

#endif  // FOOTHOLD_SIM_REPLAY_INPUT_H_
