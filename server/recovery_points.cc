#include "server/recovery_points.h"

#include "core/kinematics/kinematics.h"

namespace foothold::server {
namespace {

constexpr double kSamePlace = 1e-9;  // m, in one link's frame: rigidly the same point

bool Same(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).norm() < kSamePlace; }

}  // namespace

RecoveryPoints::RecoveryPoints(const robot::RobotModel& model) : model_(model) {
  const auto& contacts = model.contacts();
  // Whether contact c sits rigidly at `local` of `link` (or, for a joint's place, at the
  // origin of the joint's child link).
  auto at = [&](const robot::ContactPoint& c, int link, const Eigen::Vector2d& local, bool joint) {
    return (c.link == link && Same(c.local, local)) ||
           (joint && c.link == link + 1 && Same(c.local, Eigen::Vector2d::Zero()));
  };
  std::vector<bool> listed(contacts.size(), false);
  auto add_contact = [&](std::size_t i) {
    if (!listed[i]) points_.push_back({contacts[i].name, contacts[i].link, contacts[i].local});
    listed[i] = true;
  };
  // A chain point: the contact of that name when it is there, else its own entry (named
  // `other_name` when a contact elsewhere has the name).
  auto add_chain_point = [&](const std::string& name, const std::string& other_name, int link,
                             const Eigen::Vector2d& local, bool joint) {
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      if (contacts[i].name != name) continue;
      if (at(contacts[i], link, local, joint)) return add_contact(i);
      return (void)points_.push_back({other_name, link, local});
    }
    points_.push_back({name, link, local});
  };

  add_chain_point("foot", "foot_end", 0, Eigen::Vector2d::Zero(), false);
  for (int j = 0; j < model.num_joints(); ++j) {
    const robot::Joint& joint = model.joints()[j];
    add_chain_point(joint.name, joint.name + "_joint", j, joint.origin, true);
  }
  const int last = model.num_links() - 1;
  add_chain_point("hand", "hand_end", last, model.distal_point(last), false);
  for (std::size_t i = 0; i < contacts.size(); ++i) add_contact(i);
}

std::vector<std::string> RecoveryPoints::names() const {
  std::vector<std::string> out;
  for (const Point& p : points_) out.push_back(p.name);
  return out;
}

void RecoveryPoints::Fill(const Eigen::VectorXd& q,
                          google::protobuf::Map<std::string, v1::Vec2>* out) const {
  const kinematics::Kinematics k(model_, q);
  for (const Point& p : points_) {
    const Eigen::Vector2d w = k.Point(p.link, p.local);
    v1::Vec2& v = (*out)[p.name];
    v.set_x(w.x());
    v.set_y(w.y());
  }
}

}  // namespace foothold::server
