// The named points of a recovery waypoint (RecoveryWaypoint.points): every contact point,
// joint and chain end of the robot once, under names fixed by the model rather than by where
// a pose happens to put them, so that a client can draw or check a plan without the model:
// the chain is "foot", the joints in order, "hand".
//
//  * contacts by their names (skeleton5: heel, toe, knee, hip, shoulder, elbow, hand);
//  * the chain's ends: "foot" at the base end (the base link's origin; skeleton5: at the heel)
//    and "hand" at the distal end (robot::RobotModel::distal_point of the last link);
//  * joints by their names;
//  * a contact with the name of a chain point that sits rigidly there is that point (skeleton5:
//    the four joints and the hand); one elsewhere keeps the name, and the chain point becomes
//    "<joint>_joint", "foot_end" or "hand_end".
#ifndef FOOTHOLD_SERVER_RECOVERY_POINTS_H_
#define FOOTHOLD_SERVER_RECOVERY_POINTS_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/robot/model.h"
#include "foothold/v1/planner.pb.h"

namespace foothold::server {

class RecoveryPoints {
 public:
  explicit RecoveryPoints(const robot::RobotModel& model);

  // The names: the chain in order (foot, joints, hand), then the other contacts in model
  // order.
  std::vector<std::string> names() const;
  // World positions at configuration q.
  void Fill(const Eigen::VectorXd& q, google::protobuf::Map<std::string, v1::Vec2>* out) const;

 private:
  struct Point {
    std::string name;
    int link;          // the point is `local` in this link's frame
    Eigen::Vector2d local;
  };
  const robot::RobotModel& model_;
  std::vector<Point> points_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_RECOVERY_POINTS_H_
