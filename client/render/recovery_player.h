// A recovery plan as a self-contained HTML page that animates every waypoint: one pre-drawn
// SVG frame per waypoint (contact forces as arrows), a slider and a play button, and the
// current waypoint's contact state, joint torques (against their limits) and contact forces.
#ifndef FOOTHOLD_CLIENT_RENDER_RECOVERY_PLAYER_H_
#define FOOTHOLD_CLIENT_RENDER_RECOVERY_PLAYER_H_

#include <string>

#include "absl/status/statusor.h"
#include "foothold/v1/planner.pb.h"
#include "recovery_figure.h"

namespace foothold::render {

absl::StatusOr<std::string> RecoveryPlayerHtml(const RecoveryScene& scene,
                                               const v1::RecoveryPlan& plan);

}  // namespace foothold::render

#endif  // FOOTHOLD_CLIENT_RENDER_RECOVERY_PLAYER_H_
