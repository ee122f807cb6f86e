// The designated points of a robot whose tracking the replay reports: every contact point, joint
// and chain end once, named as the service names a waypoint's points (server/recovery_points.h):
// the chain "foot", the joints in order, "hand", then the other contacts; a contact that sits
// rigidly at a chain point is that point, and a chain point whose name a contact elsewhere
// carries becomes "<joint>_joint", "foot_end" or "hand_end".
#ifndef FOOTHOLD_SIM_DESIGNATED_POINTS_H_
#define FOOTHOLD_SIM_DESIGNATED_POINTS_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/robot/model.h"

namespace foothold::sim {

struct DesignatedPoint {
  std::string name;
  int link = 0;                             // fixed at `local` in this link's frame
  Eigen::Vector2d local = Eigen::Vector2d::Zero();
};

std::vector<DesignatedPoint> DesignatedPoints(const robot::RobotModel& model);

}  // namespace foothold::sim

#endif  // FOOTHOLD_SIM_DESIGNATED_POINTS_H_
