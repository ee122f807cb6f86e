// The named points of a robot: every contact point, joint and chain end once, under names fixed
// by the model rather than by where a pose happens to put them, so that a plan can be drawn,
// checked or compared (a simulation against its plan) without the model:
//
//  * contacts by their names (skeleton5: heel, toe, knee, hip, shoulder, elbow, hand);
//  * the chain's ends: "foot" at the base end (the base link's origin; skeleton5: at the heel)
//    and "hand" at the distal end (robot::RobotModel::distal_point of the last link);
//  * joints by their names;
//  * a contact with the name of a chain point that sits rigidly there is that point (skeleton5:
//    the four joints and the hand); one elsewhere keeps the name, and the chain point becomes
//    "<joint>_joint", "foot_end" or "hand_end".
//
// Immutable after construction; keeps a pointer to the model, which must outlive it.
#ifndef FOOTHOLD_CORE_KINEMATICS_NAMED_POINTS_H_
#define FOOTHOLD_CORE_KINEMATICS_NAMED_POINTS_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/robot/model.h"

namespace foothold::kinematics {

class NamedPoints {
 public:
  explicit NamedPoints(const robot::RobotModel& model);

  // The chain in order (foot, joints, hand), then the other contacts in model order.
  const std::vector<std::string>& names() const { return names_; }
  int size() const { return static_cast<int>(names_.size()); }
  // World positions at configuration q, in names() order.
  std::vector<Eigen::Vector2d> Positions(const Eigen::VectorXd& q) const;

 private:
  struct Point {
    int link;  // the point is `local` in this link's frame
    Eigen::Vector2d local;
  };
  const robot::RobotModel* model_;
  std::vector<std::string> names_;
  std::vector<Point> points_;
};

}  // namespace foothold::kinematics

#endif  // FOOTHOLD_CORE_KINEMATICS_NAMED_POINTS_H_
