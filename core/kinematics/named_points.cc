#include "core/kinematics/named_points.h"

#include "core/kinematics/kinematics.h"

namespace foothold::kinematics {
namespace {

constexpr double kSamePlace = 1e-9;  // m, in one link's frame: rigidly the same point

bool Same(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - b).norm() < kSamePlace;
}

}  // namespace

NamedPoints::NamedPoints(const robot::RobotModel& model) : model_(&model) {
  const auto& contacts = model.contacts();
  auto add = [&](const std::string& name, int link, const Eigen::Vector2d& local) {
    names_.push_back(name);
    points_.push_back({link, local});
  };
  // Whether contact c sits rigidly at `local` of `link` (or, for a joint's place, at the
  // origin of the joint's child link).
  auto at = [&](const robot::ContactPoint& c, int link, const Eigen::Vector2d& local, bool joint) {
    return (c.link == link && Same(c.local, local)) ||
           (joint && c.link == link + 1 && Same(c.local, Eigen::Vector2d::Zero()));
  };
  std::vector<bool> listed(contacts.size(), false);
  auto add_contact = [&](std::size_t i) {
    if (!listed[i]) add(contacts[i].name, contacts[i].link, contacts[i].local);
    listed[i] = true;
  };
  // A chain point: the contact of that name when it is there, else its own entry (named
  // `other_name` when a contact elsewhere has the name).
  auto add_chain_point = [&](const std::string& name, const std::string& other_name, int link,
                             const Eigen::Vector2d& local, bool joint) {
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      if (contacts[i].name != name) continue;
      if (at(contacts[i], link, local, joint)) return add_contact(i);
      return add(other_name, link, local);
    }
    add(name, link, local);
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

std::vector<Eigen::Vector2d> NamedPoints::Positions(const Eigen::VectorXd& q) const {
  const Kinematics k(*model_, q);
  std::vector<Eigen::Vector2d> out;
  out.reserve(points_.size());
  for (const Point& p : points_) out.push_back(k.Point(p.link, p.local));
  return out;
}

}  // namespace foothold::kinematics
