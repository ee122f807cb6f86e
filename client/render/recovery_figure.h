// A recovery plan as a strip of stick-figure frames on the ground (thesis figures 4-4..4-6):
// key frames only (a plan has hundreds of densified waypoints), each labelled with its
// waypoint number, contact state and peak torque ratio. The SVG says which waypoints it draws
// (root attribute data-waypoints and the caption).
#ifndef FOOTHOLD_CLIENT_RENDER_RECOVERY_FIGURE_H_
#define FOOTHOLD_CLIENT_RENDER_RECOVERY_FIGURE_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "foothold/v1/planner.pb.h"
#include "surface_shape.h"

namespace foothold::render {

// What a recovery picture needs besides the plan.
struct RecoveryScene {
  std::string title;  // e.g. "map 'getup': skeleton5 on flat"
  SurfaceShape ground;
  std::vector<std::string> joints;  // the robot's joints in chain order
};

// The waypoints a strip draws, ascending: the first, the last, the first of every new contact
// state, then the midpoints of the widest gaps until `max_frames` (never dropping a state
// change, so a plan with more changes than that gets more frames).
std::vector<int> KeyFrames(const v1::RecoveryPlan& plan, int max_frames);

// The world box every frame of the plan fits in, with a margin (one scale for all frames).
Box PlanBounds(const v1::RecoveryPlan& plan);

// The strip. InvalidArgument when a waypoint lacks a point of the chain. An infeasible plan
// gives the ground and the reason.
absl::StatusOr<std::string> RecoveryStripSvg(const RecoveryScene& scene,
                                             const v1::RecoveryPlan& plan, int max_frames = 12);

// "τ/limit 0.83 (elbow)"
std::string RatioLabel(const v1::RecoveryWaypoint& w, const v1::RecoveryPlan& plan);

}  // namespace foothold::render

#endif  // FOOTHOLD_CLIENT_RENDER_RECOVERY_FIGURE_H_
