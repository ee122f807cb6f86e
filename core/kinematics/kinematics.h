// Forward kinematics of a planar chain: link frames, points, contact Jacobians, centre of mass
// and the generalised gravity vector, all analytic (conventions in core/robot/model.h).
//
// A Kinematics object is evaluated at one configuration and then queried; Update() re-evaluates
// it in place so a hot loop allocates nothing after the first call. It keeps a reference to
// the model, which must outlive it.
#ifndef FOOTHOLD_CORE_KINEMATICS_KINEMATICS_H_
#define FOOTHOLD_CORE_KINEMATICS_KINEMATICS_H_

#include <Eigen/Core>
#include <vector>

#include "core/robot/model.h"

namespace foothold::kinematics {

using robot::Vec2;
using Matrix2X = Eigen::Matrix<double, 2, Eigen::Dynamic>;

// World pose of a link frame.
struct Frame {
  Vec2 origin = Vec2::Zero();
  double angle = 0.0;
  double cos = 1.0;
  double sin = 0.0;
  Vec2 ToWorld(const Vec2& local) const {
    return origin + Vec2(cos * local.x() - sin * local.y(), sin * local.x() + cos * local.y());
  }
};

class Kinematics {
 public:
  Kinematics(const robot::RobotModel& model, const Eigen::VectorXd& q);
  void Update(const Eigen::VectorXd& q);

  const robot::RobotModel& model() const { return *model_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Frame& link_frame(int link) const { return frames_[link]; }

  Vec2 Point(int link, const Vec2& local) const { return frames_[link].ToWorld(local); }
  Vec2 ContactPosition(int contact) const;
  // World position of joint j (the origin of link j + 1).
  Vec2 JointPosition(int joint) const { return frames_[joint + 1].origin; }

  // d(world point)/dq, 2 x num_dofs. The out-parameter form writes into a preallocated matrix.
  Matrix2X PointJacobian(int link, const Vec2& local) const;
  void PointJacobian(int link, const Vec2& local, Eigen::Ref<Matrix2X> out) const;
  Matrix2X ContactJacobian(int contact) const;

  Vec2 CenterOfMass() const;
  Matrix2X CenterOfMassJacobian() const;
  // G(q) = dV/dq with V = g * sum(m_i z_i): the static equation is G = tau + sum J_i^T f_i.
  Eigen::VectorXd GravityVector() const;
  // dG/d(delta) when every link's centre of mass moves by delta along world x: the whole mass
  // distribution displaced horizontally (model error, a push, a tracking error). The base rows
  // get the weight's moment, each joint the weight of the links beyond it; it does not depend
  // on q. Stability margins (core/statics/margin.h) use it.
  Eigen::VectorXd GravityShiftRate() const;

 private:
  const robot::RobotModel* model_;
  Eigen::VectorXd q_;
  std::vector<Frame> frames_;
};

}  // namespace foothold::kinematics

#endif  // FOOTHOLD_CORE_KINEMATICS_KINEMATICS_H_
