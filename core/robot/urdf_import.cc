#include "core/robot/urdf_import.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/robot/urdf_structure.h"
#include "text/json_text.h"
#include "text/quote.h"

namespace foothold::robot {
namespace {

constexpr double kAxisTolerance = 1e-9;

absl::Status Invalid(const std::string& m) { return absl::InvalidArgumentError(m); }

// A planar rigid transform: point in child -> point in parent.
struct Planar {
  Vec2 p = Vec2::Zero();
  double angle = 0.0;
  Vec2 Apply(const Vec2& v) const {
    const double c = std::cos(angle), s = std::sin(angle);
    return p + Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
  }
  Planar Compose(const Planar& inner) const { return {Apply(inner.p), angle + inner.angle}; }
};

// URDF pose -> planar transform, if the rotation is about y only. A rotation by a about +y is
// the planar angle -a (planar angles turn about -y; see model.h).
absl::StatusOr<Planar> ToPlanar(const urdf::Pose& pose, const std::string& what) {
  const urdf::Rotation& r = pose.rotation;
  if (std::abs(r.x) > kAxisTolerance || std::abs(r.z) > kAxisTolerance) {
    return Invalid(absl::StrCat(what,
                                " is rotated out of the x-z plane (only pitch about y is "
                                "allowed)"));
  }
  Planar t;
  t.p = Vec2(pose.position.x, pose.position.z);
  t.angle = -2.0 * std::atan2(r.y, r.w);
  return t;
}

// Mass properties accumulated over the URDF links merged into one model link.
struct MassSum {
  double mass = 0.0;
  Vec2 moment = Vec2::Zero();  // sum m c
  double second = 0.0;         // sum (I_c + m |c|^2), about the link origin
  void Add(double m, const Vec2& c, double i) {
    mass += m;
    moment += m * c;
    second += i + m * c.squaredNorm();
  }
};

struct Placement {
  int link = 0;  // model link the URDF link was merged into
  Planar pose;   // URDF link frame in the model link frame
};

absl::Status CheckKeys(const nlohmann::json& object,
                       std::initializer_list<std::string_view> allowed, const std::string& where) {
  for (const auto& [key, value] : object.items()) {
    bool known = false;
    for (std::string_view a : allowed) known = known || key == a;
    if (!known) {
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      return Invalid(absl::StrCat(where, " has unknown field ", QuoteText(key),
                                  " (expected one of: ", list, ")"));
    }
  }
  return absl::OkStatus();
}

struct Sidecar {
  std::vector<ContactPoint> contacts;
  double friction = 0.6;
};

absl::StatusOr<ContactPoint> ParseContact(const nlohmann::json& c, std::size_t i,
                                          const std::map<std::string, Placement>& placement) {
  const std::string where = absl::StrCat("contacts[", i, "]");
  if (!c.is_object() || !c.contains("name") || !c["name"].is_string()) {
    return Invalid(absl::StrCat(where, " needs a string 'name'"));
  }
  if (absl::Status keys = CheckKeys(c, {"name", "link", "position"}, where); !keys.ok())
    return keys;
  const std::string name = c["name"].get<std::string>();
  const std::string contact = absl::StrCat("contact ", QuoteText(name));
  if (!c.contains("link") || !c["link"].is_string()) {
    return Invalid(absl::StrCat(contact, " needs a string 'link'"));
  }
  const std::string link = c["link"].get<std::string>();
  auto it = placement.find(link);
  if (it == placement.end()) {
    return Invalid(
        absl::StrCat(contact, " is on link ", QuoteText(link), ", which does not exist"));
  }
  if (!c.contains("position") || !c["position"].is_array() || c["position"].size() != 2 ||
      !c["position"][0].is_number() || !c["position"][1].is_number()) {
    return Invalid(absl::StrCat(contact, " needs 'position': [x, z]"));
  }
  const Vec2 local(c["position"][0].get<double>(), c["position"][1].get<double>());
  return ContactPoint{name, it->second.link, it->second.pose.Apply(local)};
}

// The sidecar's contacts (on model links) and friction.
absl::StatusOr<Sidecar> ParseSidecar(const nlohmann::json& sidecar, const std::string& robot,
                                     const std::map<std::string, Placement>& placement) {
  if (!sidecar.is_object()) return Invalid("contacts sidecar must be a JSON object");
  if (absl::Status keys = CheckKeys(sidecar, {"robot", "friction", "contacts"}, "contacts sidecar");
      !keys.ok()) {
    return keys;
  }
  if (sidecar.contains("robot")) {
    if (!sidecar["robot"].is_string()) return Invalid("contacts sidecar 'robot' must be a string");
    if (sidecar["robot"].get<std::string>() != robot) {
      return Invalid(absl::StrCat("contacts sidecar is for robot ",
                                  QuoteText(sidecar["robot"].get<std::string>()), ", the URDF is ",
                                  QuoteText(robot)));
    }
  }
  Sidecar out;
  if (sidecar.contains("friction")) {
    if (!sidecar["friction"].is_number())
      return Invalid("contacts sidecar 'friction' must be a number");
    out.friction = sidecar["friction"].get<double>();
  }
  if (!sidecar.contains("contacts") || !sidecar["contacts"].is_array()) {
    return Invalid("contacts sidecar needs an array 'contacts'");
  }
  const nlohmann::json& list = sidecar["contacts"];
  if (list.size() > static_cast<std::size_t>(kMaxContacts)) {
    return Invalid(absl::StrCat("contacts sidecar has ", list.size(), " contacts; at most ",
                                kMaxContacts, " are supported"));
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    absl::StatusOr<ContactPoint> c = ParseContact(list[i], i, placement);
    if (!c.ok()) return c.status();
    out.contacts.push_back(*std::move(c));
  }
  return out;
}

// Adds one URDF link's inertial (if any), given its frame in the model link, to `sum`.
void AddInertial(const urdf::Link& link, const Planar& pose, MassSum& sum) {
  if (link.inertial == nullptr) return;
  const urdf::Inertial& in = *link.inertial;
  // The inertia about the plane normal: rotate the tensor into the link frame, take yy.
  Eigen::Matrix3d tensor;
  tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const urdf::Rotation& r = in.origin.rotation;
  const Eigen::Matrix3d rot = Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
  const double iyy = (rot * tensor * rot.transpose())(1, 1);
  sum.Add(in.mass, pose.Apply(Vec2(in.origin.position.x, in.origin.position.z)), iyy);
}

// A revolute or continuous URDF joint as a model joint whose origin is `at`.
absl::StatusOr<Joint> MakeJoint(const urdf::Joint& uj, const Planar& at) {
  const std::string what = absl::StrCat("joint ", QuoteText(uj.name));
  if (uj.type != urdf::Joint::REVOLUTE && uj.type != urdf::Joint::CONTINUOUS) {
    return Invalid(absl::StrCat(what,
                                " is not revolute, continuous or fixed; a planar chain "
                                "supports only those"));
  }
  const urdf::Vector3& axis = uj.axis;
  const double norm = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
  if (!(norm > 0.0) || std::abs(axis.x) > kAxisTolerance * norm ||
      std::abs(axis.z) > kAxisTolerance * norm) {
    return Invalid(absl::StrCat(what, " turns about (", axis.x, ", ", axis.y, ", ", axis.z,
                                "), not the plane normal (0, +-1, 0)"));
  }
  if (uj.limits == nullptr || !(uj.limits->effort > 0.0)) {
    return Invalid(absl::StrCat(what,
                                " needs <limit effort=...> with a positive effort (its "
                                "torque limit)"));
  }
  Joint j;
  j.name = uj.name;
  j.origin = at.p;
  j.offset = at.angle;
  j.direction = axis.y > 0.0 ? -1.0 : 1.0;
  j.torque_limit = uj.limits->effort;
  const bool continuous = uj.type == urdf::Joint::CONTINUOUS;
  j.lower = continuous ? -std::numeric_limits<double>::infinity() : uj.limits->lower;
  j.upper = continuous ? std::numeric_limits<double>::infinity() : uj.limits->upper;
  return j;
}

absl::StatusOr<RobotModel> Build(const urdf::ModelInterface& urdf, const UrdfChain& chain,
                                 const nlohmann::json& sidecar) {
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::map<std::string, Placement> placement;
  std::vector<MassSum> sums;

  Planar pose;  // current URDF link in the current model link frame
  links.push_back(Link{chain.links[0]});
  sums.emplace_back();
  for (size_t i = 0; i < chain.links.size(); ++i) {
    const std::string& name = chain.links[i];
    urdf::LinkConstSharedPtr ul = urdf.getLink(name);
    if (ul == nullptr)
      return Invalid(absl::StrCat("URDF link ", QuoteText(name), " could not be read"));
    placement[name] = {static_cast<int>(links.size()) - 1, pose};
    AddInertial(*ul, pose, sums.back());
    if (i + 1 == chain.links.size()) break;

    urdf::JointConstSharedPtr uj = urdf.getJoint(chain.joints[i]);
    if (uj == nullptr) {
      return Invalid(absl::StrCat("URDF joint ", QuoteText(chain.joints[i]), " could not be read"));
    }
    auto origin = ToPlanar(uj->parent_to_joint_origin_transform,
                           absl::StrCat("joint ", QuoteText(uj->name), " origin"));
    if (!origin.ok()) return origin.status();
    const Planar at = pose.Compose(*origin);
    if (uj->type == urdf::Joint::FIXED) {
      pose = at;  // merge the child into this model link
      continue;
    }
    absl::StatusOr<Joint> joint = MakeJoint(*uj, at);
    if (!joint.ok()) return joint.status();
    joints.push_back(*std::move(joint));
    links.push_back(Link{chain.links[i + 1]});
    sums.emplace_back();
    pose = Planar{};
  }
  for (size_t l = 0; l < links.size(); ++l) {
    const MassSum& s = sums[l];
    if (!(s.mass > 0.0)) {
      return Invalid(absl::StrCat("link ", QuoteText(links[l].name),
                                  " must have a positive mass, got ", s.mass));
    }
    links[l].mass = s.mass;
    links[l].com = s.moment / s.mass;
    links[l].inertia = std::max(0.0, s.second - s.mass * links[l].com.squaredNorm());
  }
  absl::StatusOr<Sidecar> contacts = ParseSidecar(sidecar, chain.robot_name, placement);
  if (!contacts.ok()) return contacts.status();
  return MakeRobotModel(chain.robot_name, std::move(links), std::move(joints),
                        std::move(contacts->contacts), contacts->friction);
}

absl::StatusOr<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read ", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `text` is UTF-8 without NUL bytes, or INVALID_ARGUMENT naming `what` and the byte.
absl::Status CheckText(const char* what, std::string_view text) {
  if (const std::size_t bad = FirstNonUtf8(text); bad != std::string_view::npos) {
    return Invalid(absl::StrCat(what, " is not UTF-8 text (byte ", bad, ")"));
  }
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    return Invalid(absl::StrCat(what, " holds a NUL byte (byte ", nul, ")"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<RobotModel> ParseRobot(std::string_view urdf_xml, std::string_view contacts_json) {
  // TinyXML steps over a UTF-8 lead byte's whole sequence, past the end of a cut one: both
  // parsers (ours and urdfdom's) only ever see UTF-8 without NUL bytes.
  if (absl::Status text = CheckText("URDF", urdf_xml); !text.ok()) return text;
  if (absl::Status text = CheckText("contacts sidecar", contacts_json); !text.ok()) return text;
  auto chain = CheckUrdfChain(urdf_xml);
  if (!chain.ok()) return chain.status();
  absl::StatusOr<nlohmann::json> sidecar = ParseJsonText(contacts_json);
  if (!sidecar.ok())
    return Invalid(absl::StrCat("contacts sidecar is ", sidecar.status().message()));
  // urdfdom writes what it cannot parse (user text, at any length) to its console; every
  // failure it could report is reported by the checks above and below instead.
  static std::once_flag quiet;
  std::call_once(quiet,
                 [] { console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE); });
  urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(std::string(urdf_xml));
  if (urdf == nullptr) {
    return Invalid(
        "malformed URDF: urdfdom rejected it (bad or missing attributes, e.g. a "
        "revolute joint without <limit>)");
  }
  return Build(*urdf, *chain, *sidecar);
}

absl::StatusOr<RobotModel> LoadRobotFiles(const std::string& urdf_path,
                                          const std::string& contacts_path) {
  auto urdf = ReadFile(urdf_path);
  if (!urdf.ok()) return urdf.status();
  auto contacts = ReadFile(contacts_path);
  if (!contacts.ok()) return contacts.status();
  return ParseRobot(*urdf, *contacts);
}

}  // namespace foothold::robot
