#include "core/robot/model.h"

#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "text/quote.h"

namespace foothold::robot {
namespace {

constexpr double kSamePoint = 1e-9;  // m: two body points closer than this are one point

bool Finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

absl::Status Invalid(const std::string& message) { return absl::InvalidArgumentError(message); }

// Contact lying at point `p` of `link`, or -1. A joint point belongs to both links it joins,
// so a contact designated on the neighbour at the same joint counts too.
int ContactAt(const std::vector<Joint>& joints, const std::vector<ContactPoint>& contacts, int link,
              const Vec2& p) {
  for (int c = 0; c < static_cast<int>(contacts.size()); ++c) {
    if (contacts[c].link == link && (contacts[c].local - p).norm() <= kSamePoint) return c;
  }
  const bool at_origin = p.norm() <= kSamePoint;
  const bool at_child_joint =
      link < static_cast<int>(joints.size()) && (p - joints[link].origin).norm() <= kSamePoint;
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
                                       const std::vector<ContactPoint>& contacts, int num_links) {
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

namespace {

// "link 'shin' mass must be in [1e-06, 10000] kg, got 1e+308".
absl::Status CheckRange(const std::string& what, double value, double lo, double hi,
                        const std::string& unit) {
  if (value >= lo && value <= hi) return absl::OkStatus();  // false for NaN
  return Invalid(absl::StrCat(what, " must be in [", lo, ", ", hi, "]", unit.empty() ? "" : " ",
                              unit, ", got ", value));
}

absl::Status CheckPoint(const std::string& what, const Vec2& p) {
  if (Finite(p) && p.cwiseAbs().maxCoeff() <= kMaxLength) return absl::OkStatus();
  return Invalid(absl::StrCat(what, " must be finite and within ", kMaxLength,
                              " m of its link's origin, got (", p.x(), ", ", p.y(), ")"));
}

absl::Status CheckName(const char* kind, const std::string& name, std::set<std::string>& seen) {
  bool printable = !name.empty() && name.size() <= kMaxNameBytes;
  for (char c : name) printable = printable && static_cast<unsigned char>(c) >= 0x20 && c != 0x7f;
  if (!printable) {
    return Invalid(absl::StrCat(kind, " name ", QuoteText(name), " must be 1 to ", kMaxNameBytes,
                                " bytes without control characters"));
  }
  if (!seen.insert(name).second)
    return Invalid(absl::StrCat("duplicate ", kind, " name ", QuoteText(name)));
  return absl::OkStatus();
}

absl::Status CheckLink(const Link& l, std::set<std::string>& names) {
  if (absl::Status s = CheckName("link", l.name, names); !s.ok()) return s;
  const std::string what = absl::StrCat("link ", QuoteText(l.name));
  if (!(l.mass >= kMinMass && l.mass <= kMaxMass)) {
    return Invalid(absl::StrCat(what, " must have a positive mass in [", kMinMass, ", ", kMaxMass,
                                "] kg, got ", l.mass));
  }
  if (absl::Status s = CheckRange(what + " inertia", l.inertia, 0.0, kMaxInertia, "kg m^2");
      !s.ok()) {
    return s;
  }
  return CheckPoint(what + " centre of mass", l.com);
}

absl::Status CheckJoint(const Joint& j, std::set<std::string>& names) {
  if (absl::Status s = CheckName("joint", j.name, names); !s.ok()) return s;
  const std::string what = absl::StrCat("joint ", QuoteText(j.name));
  if (absl::Status s = CheckPoint(what + " origin", j.origin); !s.ok()) return s;
  if (!std::isfinite(j.offset))
    return Invalid(absl::StrCat(what, " has a non-finite origin angle"));
  if (j.direction != 1.0 && j.direction != -1.0) {
    return Invalid(absl::StrCat(what, " direction must be +1 or -1"));
  }
  const bool continuous = std::isinf(j.lower) && j.lower < 0 && std::isinf(j.upper) && j.upper > 0;
  if (!continuous && !(std::abs(j.lower) <= kMaxJointAngle && std::abs(j.upper) <= kMaxJointAngle &&
                       j.lower <= j.upper)) {
    return Invalid(absl::StrCat(what, " limits must satisfy lower <= upper within +-",
                                kMaxJointAngle,
                                " rad (or both be infinite, a continuous joint), got lower ",
                                j.lower, ", upper ", j.upper));
  }
  return CheckRange(what + " torque limit", j.torque_limit, kMinTorque, kMaxTorque, "Nm");
}

absl::Status CheckContact(const ContactPoint& c, int num_links, std::set<std::string>& names) {
  if (absl::Status s = CheckName("contact", c.name, names); !s.ok()) return s;
  const std::string what = absl::StrCat("contact ", QuoteText(c.name));
  if (c.link < 0 || c.link >= num_links) {
    return Invalid(absl::StrCat(what, " is on link index ", c.link, ", which does not exist"));
  }
  return CheckPoint(what + " position", c.local);
}

absl::Status CheckParts(const std::string& name, const std::vector<Link>& links,
                        const std::vector<Joint>& joints, const std::vector<ContactPoint>& contacts,
                        double default_friction) {
  const std::string robot = absl::StrCat("robot ", QuoteText(name));
  if (joints.empty()) return Invalid(absl::StrCat(robot, " has no joints"));
  if (joints.size() > static_cast<std::size_t>(kMaxJoints)) {
    return Invalid(absl::StrCat(robot, " has ", joints.size(), " joints; at most ", kMaxJoints,
                                " are supported"));
  }
  if (links.size() != joints.size() + 1) {
    return Invalid(absl::StrCat(robot, ": a chain of ", joints.size(), " joints needs ",
                                joints.size() + 1, " links, got ", links.size()));
  }
  if (contacts.size() > static_cast<std::size_t>(kMaxContacts)) {
    return Invalid(absl::StrCat(robot, " has ", contacts.size(), " contact points; at most ",
                                kMaxContacts, " are supported (contact states are a bit mask)"));
  }
  std::set<std::string> names;
  for (const Link& l : links) {
    if (absl::Status s = CheckLink(l, names); !s.ok()) return s;
  }
  names.clear();
  for (const Joint& j : joints) {
    if (absl::Status s = CheckJoint(j, names); !s.ok()) return s;
  }
  names.clear();
  for (const ContactPoint& c : contacts) {
    if (absl::Status s = CheckContact(c, static_cast<int>(links.size()), names); !s.ok()) return s;
  }
  return CheckRange("friction", default_friction, 0.0, kMaxFriction, "");
}

}  // namespace

absl::StatusOr<RobotModel> MakeRobotModel(std::string name, std::vector<Link> links,
                                          std::vector<Joint> joints,
                                          std::vector<ContactPoint> contacts,
                                          double default_friction) {
  if (absl::Status s = CheckParts(name, links, joints, contacts, default_friction); !s.ok()) {
    return s;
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

std::vector<std::string> RobotModel::contact_names() const {
  std::vector<std::string> names;
  names.reserve(contacts_.size());
  for (const ContactPoint& c : contacts_) names.push_back(c.name);
  return names;
}

}  // namespace foothold::robot
