// Named fallen poses of a robot with skeleton5's contact names, laid on a ground profile by IK:
//   "prone":  face down, toes tucked (toe and knee down), the arm stretched beyond the head.
//   "supine": on the back, legs and torso flat, the arm stretched beyond the head.
//   "curled": folded face down on the knees (toe and knee down, hips over the heels, the torso on
//             the thighs, the forearm flat in front of the knees).
// "side" is refused with a reason: the model is planar (sagittal), so lying on a side is not a
// configuration it has.
// Both are placed with the first contact at the middle of the profile; on a curved ground the
// contact spacing follows chords, so a pose that cannot lie on that ground is an error.
#ifndef FOOTHOLD_CORE_PIM_NAMED_POSES_H_
#define FOOTHOLD_CORE_PIM_NAMED_POSES_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/robot/model.h"

namespace foothold::pim {

std::vector<std::string> PoseNames();

absl::StatusOr<Eigen::VectorXd> NamedPose(const robot::RobotModel& model,
                                          const geometry::Surface& ground,
                                          const std::string& name);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_NAMED_POSES_H_
