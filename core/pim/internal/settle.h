// Settling a reported pose onto the ground. A state estimator is never exact: a fallen robot's
// pose arrives a few millimetres above or below the ground. Within a tolerance the pose is
// settled: the nearest resting pose, found by IK from the reported one, with its contacts on the
// surface, nothing below it, joint limits kept, and in equilibrium (with the checker's limits
// and stability margin). Beyond the tolerance the pose is an error that says by how much.
//
// The resting pose is searched over contact sets: every designated contact within the
// tolerance of the ground placed on its nearest surface point, then with one or two of those
// that were above the ground left off it; of the sets whose IK converges to a resting pose
// that moves no named point (kinematics::NamedPoints) by more than the tolerance, the one
// that moves the points least wins. A pose that already rests exactly is returned unchanged.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_SETTLE_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_SETTLE_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/pim/internal/pose_check.h"

namespace foothold::pim {

// `what` names the pose in messages ("start", "goal"). Errors (INVALID_ARGUMENT, naming `what`
// and the distance): a tolerance outside [0, kMaxSettleTolerance], a pose of the wrong size or
// not finite, no contact within the tolerance of the ground, a point deeper below it than the
// tolerance.
absl::StatusOr<Settled> SettleOnGround(const PoseChecker& poses, const Eigen::VectorXd& q,
                                       double tolerance, const std::string& what);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_SETTLE_H_
