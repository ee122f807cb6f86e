#include "core/robot/model.h"

#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"

namespace foothold::robot {
namespace {

constexpr double kSamePoint = 1e-9;  // m: two body points closer than this are one point

bool Finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

absl::Status Invalid(const std::string& message) {
  return absl::InvalidArgumentError(message);
}

// Contact lying at point `p` of `link`, or -1. A joint point belongs to both links it joins,
// so a contact designated on the neighbour at the same joint counts too.
int ContactAt(const std::vector<Joint>& joints, const std::vector<ContactPoint>& contacts,
              int link, const Vec2& p) {
  for (int c = 0; c < static_cast<int>(contacts.size()); ++c) {
    if (contacts[c].link == link && (contacts[c].local - p).norm() <= kSamePoint) return c;
  }
  const bool at_origin = p.norm() <= kSamePoint;
  const bool at_child_joint = link < static_cast<int>(joints.size()) &&
                              (p - joints[link].origin).norm() <= kSamePoint;
  for (int c = 0; c < static_cast<int>(contacts.size()); ++c) {
    const ContactPoint& k = contacts[c];
    if (at_origin && link > 0 && k.link == link - 1 &&
        (k.local - joints[link - 1].origin).norm() <= kSamePoint) {
      return c;
    }
    if (at_child_joint && k.link == link + 1 && k.local.norm() <= kSamePoint) return c;
  }
  return -1;
}

// Each link is drawn as straight pieces from its origin (the joint it hangs from, or the base
// origin) to its child joint and to each of its contact points: for skeleton5 that is the shin,
// thigh, torso, upper arm, forearm, and the sole from heel to toe.
std::vector<BodySegment> BuildSegments(const std::vector<Joint>& joints,
                                       const std::vector<ContactPoint>& contacts,
                                       int num_links) {
  std::vector<BodySegment> segments;
  for (int link = 0; link < num_links; ++link) {
    std::vector<Vec2> ends;
    if (link < static_cast<int>(joints.size())) ends.push_back(joints[link].origin);
    for (const ContactPoint& c : contacts) {
      if (c.link == link) ends.push_back(c.local);
    }
    std::vector<Vec2> unique;
    for (const Vec2& e : ends) {
      if (e.norm() <= kSamePoint) continue;
      bool seen = false;
      for (const Vec2& u : unique) seen = seen || (u - e).norm() <= kSamePoint;
      if (!seen) unique.push_back(e);
    }
    for (const Vec2& e : unique) {
      BodySegment s;
      s.link = link;
      s.a = Vec2::Zero();
      s.b = e;
      s.contact_a = ContactAt(joints, contacts, link, s.a);
      s.contact_b = ContactAt(joints, contacts, link, s.b);
      segments.push_back(s);
    }
  }
  return segments;
}

}  // namespace

std::optional<int> RobotModel::FindLink(std::string_view name) const {
  for (int i = 0; i < num_links(); ++i) {
    if (links_[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<int> RobotModel::FindJoint(std::string_view name) const {
  for (int i = 0; i < num_joints(); ++i) {
    if (joints_[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<int> RobotModel::FindContact(std::string_view name) const {
  for (int i = 0; i < num_contacts(); ++i) {
    if (contacts_[i].name == name) return i;
  }
  return std::nullopt;
}

Eigen::VectorXd RobotModel::torque_limits() const {
  Eigen::VectorXd t(num_joints());
  for (int j = 0; j < num_joints(); ++j) t[j] = joints_[j].torque_limit;
  return t;
}

Eigen::VectorXd RobotModel::lower_bounds() const {
  Eigen::VectorXd b(num_dofs());
  b.head<kBaseDofs>().setConstant(-std::numeric_limits<double>::infinity());
  for (int j = 0; j < num_joints(); ++j) b[kBaseDofs + j] = joints_[j].lower;
  return b;
}

Eigen::VectorXd RobotModel::upper_bounds() const {
  Eigen::VectorXd b(num_dofs());
  b.head<kBaseDofs>().setConstant(std::numeric_limits<double>::infinity());
  for (int j = 0; j < num_joints(); ++j) b[kBaseDofs + j] = joints_[j].upper;
  return b;
}

Vec2 RobotModel::distal_point(int link) const {
  Vec2 best = Vec2::Zero();
  if (link < num_joints()) best = joints_[link].origin;
  for (const ContactPoint& c : contacts_) {
    if (c.link == link && c.local.norm() > best.norm()) best = c.local;
  }
  return best;
}

absl::StatusOr<RobotModel> MakeRobotModel(std::string name, std::vector<Link> links,
                                          std::vector<Joint> joints,
                                          std::vector<ContactPoint> contacts,
                                          double default_friction) {
  if (joints.empty()) return Invalid(absl::StrCat("robot '", name, "' has no joints"));
  if (links.size() != joints.size() + 1) {
    return Invalid(absl::StrCat("robot '", name, "': a chain of ", joints.size(),
                                " joints needs ", joints.size() + 1, " links, got ",
                                links.size()));
  }
  std::set<std::string> names;
  for (const Link& l : links) {
    if (!names.insert(l.name).second) return Invalid(absl::StrCat("duplicate link name '", l.name, "'"));
    if (!std::isfinite(l.mass) || l.mass <= 0.0) {
      return Invalid(absl::StrCat("link '", l.name, "' must have a positive mass, got ", l.mass));
    }
    if (!std::isfinite(l.inertia) || l.inertia < 0.0) {
      return Invalid(absl::StrCat("link '", l.name, "' has a negative inertia: ", l.inertia));
    }
    if (!Finite(l.com)) return Invalid(absl::StrCat("link '", l.name, "' has a non-finite centre of mass"));
  }
  names.clear();
  for (const Joint& j : joints) {
    if (!names.insert(j.name).second) return Invalid(absl::StrCat("duplicate joint name '", j.name, "'"));
    if (!Finite(j.origin) || !std::isfinite(j.offset)) {
      return Invalid(absl::StrCat("joint '", j.name, "' has a non-finite origin"));
    }
    if (j.direction != 1.0 && j.direction != -1.0) {
      return Invalid(absl::StrCat("joint '", j.name, "' direction must be +1 or -1"));
    }
    if (std::isnan(j.lower) || std::isnan(j.upper) || j.lower > j.upper) {
      return Invalid(absl::StrCat("joint '", j.name, "' has lower limit ", j.lower,
                                  " above upper limit ", j.upper));
    }
    if (!(j.torque_limit > 0.0)) {
      return Invalid(absl::StrCat("joint '", j.name, "' must have a positive torque limit, got ",
                                  j.torque_limit));
    }
  }
  names.clear();
  for (const ContactPoint& c : contacts) {
    if (!names.insert(c.name).second) return Invalid(absl::StrCat("duplicate contact name '", c.name, "'"));
    if (c.link < 0 || c.link >= static_cast<int>(links.size())) {
      return Invalid(absl::StrCat("contact '", c.name, "' is on link index ", c.link,
                                  ", which does not exist"));
    }
    if (!Finite(c.local)) return Invalid(absl::StrCat("contact '", c.name, "' has a non-finite position"));
  }
  if (!std::isfinite(default_friction) || default_friction < 0.0) {
    return Invalid(absl::StrCat("friction must be >= 0, got ", default_friction));
  }

  RobotModel m;
  m.name_ = std::move(name);
  m.segments_ = BuildSegments(joints, contacts, static_cast<int>(links.size()));
  m.links_ = std::move(links);
  m.joints_ = std::move(joints);
  m.contacts_ = std::move(contacts);
  m.default_friction_ = default_friction;
  for (const Link& l : m.links_) m.total_mass_ += l.mass;
  return m;
}

}  // namespace foothold::robot
