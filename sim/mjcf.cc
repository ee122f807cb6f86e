#include "sim/mjcf.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "text/xml_escape.h"

namespace foothold::sim {
namespace {

using Vec2 = Eigen::Vector2d;

// Positions exact to the last bit, so the model agrees with the core's to rounding.
std::string Num(double v) { return absl::StrFormat("%.17g", v); }
// A planar point (x, z) as an MJCF position.
std::string Pos(const Vec2& p) { return absl::StrCat(Num(p.x()), " 0 ", Num(p.y())); }
// A planar rotation by `angle` (counter-clockwise in x-z) as an MJCF orientation.
std::string Turn(double angle) { return absl::StrCat("0 -1 0 ", Num(angle)); }

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

absl::Status CheckOptions(const robot::RobotModel& model, const MjcfOptions& o) {
  if (!Positive(o.contact_radius)) {
    return absl::InvalidArgumentError(
        absl::StrCat("contact_radius must be > 0, got ", o.contact_radius));
  }
  if (!Positive(o.link_radius) || o.link_radius >= o.contact_radius) {
    return absl::InvalidArgumentError(absl::StrCat("link_radius must be in (0, contact_radius = ",
                                                   o.contact_radius, "), got ", o.link_radius));
  }
  if (!Positive(o.ground_thickness)) {
    return absl::InvalidArgumentError(
        absl::StrCat("ground_thickness must be > 0, got ", o.ground_thickness));
  }
  if (!std::isfinite(o.touch_distance) || o.touch_distance < 0.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("touch_distance must be >= 0, got ", o.touch_distance));
  }
  if (!Positive(o.min_inertia)) {
    return absl::InvalidArgumentError(absl::StrCat("min_inertia must be > 0, got ", o.min_inertia));
  }
  if (!Positive(o.timestep)) {
    return absl::InvalidArgumentError(absl::StrCat("timestep must be > 0, got ", o.timestep));
  }
  if (o.torque_limits.size() != 0 && o.torque_limits.size() != model.num_joints()) {
    return absl::InvalidArgumentError(absl::StrCat("torque_limits has ", o.torque_limits.size(),
                                                   " entries; the robot has ", model.num_joints(),
                                                   " joints"));
  }
  for (int j = 0; j < o.torque_limits.size(); ++j) {
    if (!std::isfinite(o.torque_limits[j]) || o.torque_limits[j] < 0.0) {
      return absl::InvalidArgumentError(
          absl::StrCat("torque_limits[", j, "] (", model.joints()[j].name,
                       ") must be finite and >= 0, got ", o.torque_limits[j]));
    }
  }
  return absl::OkStatus();
}

absl::Status CheckGround(const geometry::Surface& ground) {
  if (ground.num_loops() != 1 || ground.loops()[0].shape != geometry::LoopShape::kProfile) {
    return absl::InvalidArgumentError(absl::StrCat(
        "ground '", ground.name(), "' must be one open profile (a recovery ground), got ",
        ground.num_loops(), " loop(s)", ground.num_loops() == 1 ? " that is closed" : ""));
  }
  if (ground.loops()[0].vertices.size() < 2) {
    return absl::InvalidArgumentError(
        absl::StrCat("ground '", ground.name(), "' has fewer than 2 points"));
  }
  return absl::OkStatus();
}

// True if every vertex lies on the line through the first and last (a flat or inclined plane).
bool Straight(const std::vector<Vec2>& v) {
  const Vec2 d = v.back() - v.front();
  const double length = d.norm();
  for (const Vec2& p : v) {
    const Vec2 r = p - v.front();
    if (std::abs(d.x() * r.y() - d.y() * r.x()) > 1e-12 * length * length || r.dot(d) < -1e-12)
      return false;
  }
  return true;
}

// The free side of the segment a -> b (its normal is the tangent turned +90 degrees).
Vec2 Normal(const Vec2& a, const Vec2& b) {
  const Vec2 t = (b - a).normalized();
  return Vec2(-t.y(), t.x());
}

// Deep enough to stop a sphere, but not so deep that the box comes out of the ground again
// (the other side of a narrow crest).
double BoxDepth(const geometry::Surface& ground, const Vec2& a, const Vec2& b, double offset,
                double thickness) {
  const Vec2 n = Normal(a, b);
  double depth = thickness;
  while (depth > 0.01 * thickness && (ground.SignedDistance(a - (offset + depth) * n) >= 0.0 ||
                                      ground.SignedDistance(b - (offset + depth) * n) >= 0.0)) {
    depth *= 0.5;
  }
  return depth;
}

// Half the boxes' width across the plane: the robot's geoms all lie on y = 0, and narrow boxes
// keep MuJoCo's bounding-sphere test from pairing every robot geom with every box.
constexpr double kBoxHalfWidth = 0.05;  // m

std::string GroundXml(const geometry::Surface& ground, const MjcfOptions& o) {
  const geometry::Loop& loop = ground.loops()[0];
  const std::string common =
      absl::StrCat(" contype=\"0\" conaffinity=\"1\" condim=\"3\" priority=\"1\" friction=\"",
                   Num(loop.friction), " 0 0\" margin=\"", Num(o.touch_distance), "\" gap=\"",
                   Num(o.touch_distance), "\" rgba=\"0.55 0.5 0.45 1\"/>\n");
  const std::vector<Vec2>& v = loop.vertices;
  if (Straight(v)) {
    const Vec2 t = (v.back() - v.front()).normalized();
    const Vec2 at = v.front() - o.contact_radius * Normal(v.front(), v.back());
    return absl::StrCat("    <geom name=\"", GroundName(0),
                        "\" type=\"plane\" size=\"0 0 1\" pos=\"", Pos(at), "\" axisangle=\"",
                        Turn(std::atan2(t.y(), t.x())), "\"", common);
  }
  std::string out;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const Vec2 &a = v[i], &b = v[i + 1];
    const Vec2 t = b - a, n = Normal(a, b);
    const double depth = BoxDepth(ground, a, b, o.contact_radius, o.ground_thickness);
    const Vec2 centre = 0.5 * (a + b) - (o.contact_radius + 0.5 * depth) * n;
    // A static body per box, so that MuJoCo's broad phase (by body) skips the far ones.
    const std::string name = GroundName(static_cast<int>(i));
    absl::StrAppend(&out, "    <body name=\"", name, "\" pos=\"", Pos(centre), "\" axisangle=\"",
                    Turn(std::atan2(t.y(), t.x())), "\">\n      <geom name=\"", name,
                    "\" type=\"box\" size=\"", Num(0.5 * t.norm()), " ", Num(kBoxHalfWidth), " ",
                    Num(0.5 * depth), "\"", common, "    </body>\n");
  }
  return out;
}

std::string RangeXml(const robot::Joint& j) {
  if (std::isinf(j.lower) && std::isinf(j.upper)) return "limited=\"false\"";
  // MuJoCo has no half-limited joint: an open side is a stop that cannot be reached.
  constexpr double kOpen = 1e6;  // rad
  const double lo = std::isinf(j.lower) ? j.upper - kOpen : j.lower;
  const double hi = std::isinf(j.upper) ? j.lower + kOpen : j.upper;
  return absl::StrCat("limited=\"true\" range=\"", Num(lo), " ", Num(hi), "\"");
}

// Everything fixed on one link: inertia, contact spheres and sites, capsules.
std::string LinkContentXml(const robot::RobotModel& model, int link, const MjcfOptions& o,
                           const std::string& indent) {
  const robot::Link& l = model.links()[link];
  const std::string inertia = Num(std::max(l.inertia, o.min_inertia));
  std::string out =
      absl::StrCat(indent, "<inertial pos=\"", Pos(l.com), "\" mass=\"", Num(l.mass),
                   "\" diaginertia=\"", inertia, " ", inertia, " ", inertia, "\"/>\n");
  const std::string robot_geom = " contype=\"1\" conaffinity=\"0\" condim=\"3\"";
  for (const robot::ContactPoint& c : model.contacts()) {
    if (c.link != link) continue;
    absl::StrAppend(&out, indent, "<geom name=\"", XmlEscape(PointName(c.name)),
                    "\" type=\"sphere\" size=\"", Num(o.contact_radius), "\" pos=\"", Pos(c.local),
                    "\"", robot_geom, " rgba=\"0.9 0.3 0.2 1\"/>\n", indent, "<site name=\"",
                    XmlEscape(PointName(c.name)), "\" pos=\"", Pos(c.local), "\" size=\"",
                    Num(0.5 * o.contact_radius), "\"/>\n");
  }
  int k = 0;
  for (const robot::BodySegment& s : model.body_segments()) {
    if (s.link != link) continue;
    absl::StrAppend(&out, indent, "<geom name=\"", XmlEscape(LinkCapsuleName(l.name, k++)),
                    "\" type=\"capsule\" size=\"", Num(o.link_radius), "\" fromto=\"", Pos(s.a),
                    " ", Pos(s.b), "\"", robot_geom, " rgba=\"0.3 0.4 0.8 1\"/>\n");
  }
  return out;
}

std::string BodiesXml(const robot::RobotModel& model, const MjcfOptions& o) {
  std::string out = absl::StrCat(
      "    <body name=\"", XmlEscape(LinkBodyName(model.links()[0].name)), "\">\n",
      "      <joint name=\"base:x\" type=\"slide\" axis=\"1 0 0\" limited=\"false\"/>\n",
      "      <joint name=\"base:z\" type=\"slide\" axis=\"0 0 1\" limited=\"false\"/>\n",
      "      <joint name=\"base:pitch\" type=\"hinge\" axis=\"0 -1 0\" limited=\"false\"/>\n",
      LinkContentXml(model, 0, o, "      "));
  std::string closing = "    </body>\n";
  for (int j = 0; j < model.num_joints(); ++j) {
    const robot::Joint& joint = model.joints()[j];
    const std::string indent(6 + 2 * j, ' ');
    absl::StrAppend(&out, indent, "<body name=\"",
                    XmlEscape(LinkBodyName(model.links()[j + 1].name)), "\" pos=\"",
                    Pos(joint.origin), "\" axisangle=\"", Turn(joint.offset), "\">\n", indent,
                    "  <joint name=\"", XmlEscape(JointName(joint.name)),
                    "\" type=\"hinge\" axis=\"0 ", Num(-joint.direction), " 0\" ", RangeXml(joint),
                    "/>\n", LinkContentXml(model, j + 1, o, indent + "  "));
    closing = absl::StrCat(indent, "</body>\n", closing);
  }
  return out + closing;
}

std::string ActuatorsXml(const robot::RobotModel& model, const Eigen::VectorXd& limits) {
  std::string out = "  <actuator>\n";
  for (int j = 0; j < model.num_joints(); ++j) {
    const std::string& name = model.joints()[j].name;
    const std::string range = limits[j] > 0.0
                                  ? absl::StrCat("ctrllimited=\"true\" ctrlrange=\"",
                                                 Num(-limits[j]), " ", Num(limits[j]), "\"")
                                  : "ctrllimited=\"false\"";
    absl::StrAppend(&out, "    <motor name=\"", XmlEscape(MotorName(name)), "\" joint=\"",
                    XmlEscape(JointName(name)), "\" gear=\"1\" ", range, "/>\n");
  }
  return out + "  </actuator>\n";
}

}  // namespace

std::string PointName(const std::string& contact) { return "point:" + contact; }
std::string JointName(const std::string& joint) { return "joint:" + joint; }
std::string MotorName(const std::string& joint) { return "motor:" + joint; }
std::string LinkBodyName(const std::string& link) { return "link:" + link; }
std::string LinkCapsuleName(const std::string& link, int k) {
  return absl::StrCat("link:", link, ":", k);
}
std::string GroundName(int k) { return absl::StrCat("ground:", k); }

absl::StatusOr<std::string> MjcfFor(const robot::RobotModel& model, const geometry::Surface& ground,
                                    const MjcfOptions& options) {
  if (absl::Status s = CheckOptions(model, options); !s.ok()) return s;
  if (absl::Status s = CheckGround(ground); !s.ok()) return s;
  const Eigen::VectorXd limits =
      options.torque_limits.size() ? options.torque_limits : model.torque_limits();
  return absl::StrCat("<mujoco model=\"", XmlEscape(model.name()), "\">\n",
                      "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n",
                      "  <option timestep=\"", Num(options.timestep), "\" gravity=\"0 0 ",
                      Num(-robot::kGravity), "\" integrator=\"Euler\" cone=\"elliptic\"/>\n",
                      "  <size nconmax=\"200\" njmax=\"1000\"/>\n", "  <worldbody>\n",
                      GroundXml(ground, options), BodiesXml(model, options), "  </worldbody>\n",
                      ActuatorsXml(model, limits), "</mujoco>\n");
}

}  // namespace foothold::sim
