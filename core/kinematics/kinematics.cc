#include "core/kinematics/kinematics.h"

#include <cassert>
#include <cmath>

namespace foothold::kinematics {
namespace {

// Velocity of point p when the frame turns about `pivot` at unit rate (counter-clockwise).
Vec2 Perp(const Vec2& p, const Vec2& pivot) {
  return Vec2(-(p.y() - pivot.y()), p.x() - pivot.x());
}

}  // namespace

Kinematics::Kinematics(const robot::RobotModel& model, const Eigen::VectorXd& q)
    : model_(&model), frames_(model.num_links()) {
  Update(q);
}

void Kinematics::Update(const Eigen::VectorXd& q) {
  assert(q.size() == model_->num_dofs());
  q_ = q;
  const auto& joints = model_->joints();
  Frame f;
  f.origin = Vec2(q[0], q[1]);
  f.angle = q[2];
  f.cos = std::cos(f.angle);
  f.sin = std::sin(f.angle);
  frames_[0] = f;
  for (int j = 0; j < model_->num_joints(); ++j) {
    const robot::Joint& joint = joints[j];
    Frame child;
    child.origin = frames_[j].ToWorld(joint.origin);
    child.angle = frames_[j].angle + joint.offset + joint.direction * q[robot::kBaseDofs + j];
    child.cos = std::cos(child.angle);
    child.sin = std::sin(child.angle);
    frames_[j + 1] = child;
  }
}

Vec2 Kinematics::ContactPosition(int contact) const {
  const robot::ContactPoint& c = model_->contacts()[contact];
  return Point(c.link, c.local);
}

void Kinematics::PointJacobian(int link, const Vec2& local, Eigen::Ref<Matrix2X> out) const {
  const Vec2 p = Point(link, local);
  out.setZero();
  out(0, 0) = 1.0;
  out(1, 1) = 1.0;
  out.col(2) = Perp(p, frames_[0].origin);
  // Joint j turns links j + 1 and beyond about its own position.
  for (int j = 0; j < link; ++j) {
    out.col(robot::kBaseDofs + j) = model_->joints()[j].direction * Perp(p, frames_[j + 1].origin);
  }
}

Matrix2X Kinematics::PointJacobian(int link, const Vec2& local) const {
  Matrix2X J(2, model_->num_dofs());
  PointJacobian(link, local, J);
  return J;
}

Matrix2X Kinematics::ContactJacobian(int contact) const {
  const robot::ContactPoint& c = model_->contacts()[contact];
  return PointJacobian(c.link, c.local);
}

Vec2 Kinematics::CenterOfMass() const {
  Vec2 sum = Vec2::Zero();
  for (int i = 0; i < model_->num_links(); ++i) {
    const robot::Link& l = model_->links()[i];
    sum += l.mass * Point(i, l.com);
  }
  return sum / model_->total_mass();
}

Matrix2X Kinematics::CenterOfMassJacobian() const {
  const int n = model_->num_dofs();
  Matrix2X J = Matrix2X::Zero(2, n);
  Matrix2X Ji(2, n);
  for (int i = 0; i < model_->num_links(); ++i) {
    const robot::Link& l = model_->links()[i];
    PointJacobian(i, l.com, Ji);
    J += l.mass * Ji;
  }
  return J / model_->total_mass();
}

Eigen::VectorXd Kinematics::GravityVector() const {
  // Only the z row of each link's centre-of-mass Jacobian matters; build it directly.
  const int n = model_->num_dofs();
  Eigen::VectorXd G = Eigen::VectorXd::Zero(n);
  const Vec2 base = frames_[0].origin;
  for (int i = 0; i < model_->num_links(); ++i) {
    const robot::Link& l = model_->links()[i];
    const double w = l.mass * robot::kGravity;
    const Vec2 c = Point(i, l.com);
    G[1] += w;
    G[2] += w * (c.x() - base.x());
    for (int j = 0; j < i; ++j) {
      G[robot::kBaseDofs + j] +=
          w * model_->joints()[j].direction * (c.x() - frames_[j + 1].origin.x());
    }
  }
  return G;
}

Eigen::VectorXd Kinematics::GravityShiftRate() const {
  // G[2] and G[3 + j] are sums of w_i (c_i.x - pivot.x) (GravityVector): moving every c_i by
  // delta along x adds delta w_i to each term.
  const int n = model_->num_dofs();
  Eigen::VectorXd rate = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < model_->num_links(); ++i) {
    const double w = model_->links()[i].mass * robot::kGravity;
    rate[2] += w;
    for (int j = 0; j < i; ++j) rate[robot::kBaseDofs + j] += w * model_->joints()[j].direction;
  }
  return rate;
}

}  // namespace foothold::kinematics
