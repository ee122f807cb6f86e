// One recovery waypoint as a stick figure, from the named world points the plan carries
// (RecoveryWaypoint.points): the chain foot -> joints in chain order -> hand, every other point
// (a toe, say) joined to the nearest point of the chain, and the contacts of the waypoint's
// state marked. No robot model is needed, only the joint order.
#ifndef FOOTHOLD_CLIENT_RENDER_STICK_FIGURE_H_
#define FOOTHOLD_CLIENT_RENDER_STICK_FIGURE_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "foothold/v1/planner.pb.h"
#include "svg.h"

namespace foothold::render {

// The chain's points in order: "foot", each joint ("<joint>_joint" when the plan has it, i.e.
// a contact of the same name sits elsewhere; else "<joint>"), "hand" (server/recovery_points.h).
// InvalidArgument naming the waypoint and the point when one is missing.
absl::StatusOr<std::vector<Point>> ChainPoints(const v1::RecoveryWaypoint& w, int index,
                                               const std::vector<std::string>& joints);

Box WaypointBounds(const v1::RecoveryWaypoint& w);

struct StickStyle {
  double line_px = 3.0;
  double contact_px = 4.0;
  // Contact force arrows: metres per newton; 0 draws none.
  double force_scale = 0.0;
  std::string colour = "#1f4e8c";  // the body's lines
};

// Draws the figure (the chain must have been checked with ChainPoints).
void DrawStickFigure(XmlWriter& svg, const Viewport& view, const v1::RecoveryWaypoint& w,
                     const std::vector<Point>& chain, const StickStyle& style);

// The joint with the largest |tau| / limit of a waypoint ("" when no limits are known).
std::string PeakJoint(const v1::RecoveryWaypoint& w, const v1::RecoveryPlan& plan);

}  // namespace foothold::render

#endif  // FOOTHOLD_CLIENT_RENDER_STICK_FIGURE_H_
