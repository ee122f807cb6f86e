#include "sim/designated_points.h"

namespace foothold::sim {
namespace {

constexpr double kSamePlace = 1e-9;  // m, in one link's frame: rigidly the same point

bool Same(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).norm() < kSamePlace; }

}  // namespace

std::vector<DesignatedPoint> DesignatedPoints(const robot::RobotModel& model) {
  const std::vector<robot::ContactPoint>& contacts = model.contacts();
  std::vector<DesignatedPoint> points;
  std::vector<bool> listed(contacts.size(), false);
  auto add_contact = [&](std::size_t i) {
    if (!listed[i]) points.push_back({contacts[i].name, contacts[i].link, contacts[i].local});
    listed[i] = true;
  };
  // Whether contact c sits rigidly at `local` of `link` (a joint's place is also the origin of
  // the joint's child link).
  auto at = [&](const robot::ContactPoint& c, int link, const Eigen::Vector2d& local, bool joint) {
    return (c.link == link && Same(c.local, local)) ||
           (joint && c.link == link + 1 && Same(c.local, Eigen::Vector2d::Zero()));
  };
  auto add_chain_point = [&](const std::string& name, const std::string& other_name, int link,
                             const Eigen::Vector2d& local, bool joint) {
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      if (contacts[i].name != name) continue;
      if (at(contacts[i], link, local, joint)) return add_contact(i);
      return points.push_back({other_name, link, local});
    }
    points.push_back({name, link, local});
  };
  add_chain_point("foot", "foot_end", 0, Eigen::Vector2d::Zero(), false);
  for (int j = 0; j < model.num_joints(); ++j) {
    const robot::Joint& joint = model.joints()[j];
    add_chain_point(joint.name, joint.name + "_joint", j, joint.origin, true);
  }
  const int last = model.num_links() - 1;
  add_chain_point("hand", "hand_end", last, model.distal_point(last), false);
  for (std::size_t i = 0; i < contacts.size(); ++i) add_contact(i);
  return points;
}

}  // namespace foothold::sim
