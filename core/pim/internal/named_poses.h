// Named fallen poses of any robot, derived from its own chain and laid on a ground profile.
//
// The chain splits at the upright link of its standing goal (standing.h; skeleton5: the torso):
// the legs are the links from the base (where the feet are) up to it, the arm the links beyond
// it. The robot's front is the side its feet point to when it stands (its reference pose).
//   "prone":  lying on the front, the legs as they stand (their joints at 0), the arm stretched
//             beyond the head (each joint beyond the upright link set, within its limits, to
//             continue the link before it);
//   "supine": the same, lying on the back;
//   "curled": folded face down on the knees: the shin (the first leg link at least half as long
//             as the longest; a foot before it keeps its standing angle) lying on its front,
//             each leg joint beyond it starting from the limit farthest from straight (the
//             hips over the heels, the trunk on the thighs), the arm reaching forward to the
//             ground.
// "side" is refused with a reason: the model is planar (sagittal), so lying on a side is not a
// configuration it has.
//
// A pose is laid at the middle of the profile (on uneven ground, where it does not fit there,
// at the nearest place up to 1 m away, in 0.1 m steps): oriented (prone and supine: the
// upright link level; curled: the shin level), dropped until its lowest contact touches, then
// relaxed by IK so that the contacts on its ground side rest on the ground: on each link the
// contacts of the lower hull of its points, each at its nearest ground point, contacts fixed to
// one link a chord apart (placement.h, NearestPlacement). Layouts that leave one or two of them
// (the highest first, never the first) off the ground are tried next; the first that rests in
// static equilibrium under the robot's own limits is the pose. Where the arm stretched beyond
// the head does not fit the ground (a valley), prone and supine lie with it along the body.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_NAMED_POSES_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_NAMED_POSES_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/pim/recovery_query.h"
#include "core/robot/model.h"

namespace foothold::pim {

// INVALID_ARGUMENT for an unknown name or "side"; FAILED_PRECONDITION when the robot has no
// standing goal (standing.h) or the pose cannot rest on this ground (with the reason).
absl::StatusOr<Eigen::VectorXd> NamedPose(const robot::RobotModel& model,
                                          const geometry::Surface& ground, const std::string& name);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_NAMED_POSES_H_
