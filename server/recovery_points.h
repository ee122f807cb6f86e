// The named points of a recovery waypoint (RecoveryWaypoint.points), as the wire carries them:
// kinematics::NamedPoints (core/kinematics/named_points.h) says which points and their names.
#ifndef FOOTHOLD_SERVER_RECOVERY_POINTS_H_
#define FOOTHOLD_SERVER_RECOVERY_POINTS_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/kinematics/named_points.h"
#include "foothold/v1/planner.pb.h"

namespace foothold::server {

class RecoveryPoints {
 public:
  explicit RecoveryPoints(const robot::RobotModel& model) : points_(model) {}

  const std::vector<std::string>& names() const { return points_.names(); }
  // World positions at configuration q.
  void Fill(const Eigen::VectorXd& q, google::protobuf::Map<std::string, v1::Vec2>* out) const;

 private:
  kinematics::NamedPoints points_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_RECOVERY_POINTS_H_
