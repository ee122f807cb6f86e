#include "stick_figure.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace foothold::render {
namespace {

constexpr const char* kContactColour = "#d62f1f";
constexpr const char* kForceColour = "#2a8f3a";

Point At(const v1::Vec2& v) { return {v.x(), v.y()}; }

double Distance(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

absl::StatusOr<std::vector<Point>> ChainPoints(const v1::RecoveryWaypoint& w, int index,
                                               const std::vector<std::string>& joints) {
  std::vector<std::string> names = {"foot"};
  for (const std::string& j : joints)
    names.push_back(w.points().contains(j + "_joint") ? j + "_joint" : j);
  names.push_back("hand");
  std::vector<Point> chain;
  for (const std::string& n : names) {
    auto it = w.points().find(n);
    if (it == w.points().end()) {
      return absl::InvalidArgumentError("waypoint " + std::to_string(index) + " has no point '" +
                                        n + "' to draw");
    }
    chain.push_back(At(it->second));
  }
  return chain;
}

Box WaypointBounds(const v1::RecoveryWaypoint& w) {
  Box b;
  for (const auto& [name, p] : w.points()) b.Add(At(p));
  return b;
}

void DrawStickFigure(XmlWriter& svg, const Viewport& view, const v1::RecoveryWaypoint& w,
                     const std::vector<Point>& chain, const StickStyle& style) {
  const std::string line = Num(style.line_px, 1);
  // Points off the chain hang on its nearest vertex (a foot's toe on the heel).
  std::map<std::string, Point> sorted;
  for (const auto& [name, p] : w.points()) sorted[name] = At(p);
  for (const auto& [name, p] : sorted) {
    // (`at` and not `p` in the lambda: clang 14 cannot capture a structured binding.)
    auto nearest = std::min_element(chain.begin(), chain.end(), [&, at = p](Point a, Point b) {
      return Distance(a, at) < Distance(b, at);
    });
    if (Distance(*nearest, p) < 1e-6) continue;
    svg.Empty("line", {{"x1", Num(view.X(nearest->x))},
                       {"y1", Num(view.Y(nearest->y))},
                       {"x2", Num(view.X(p.x))},
                       {"y2", Num(view.Y(p.y))},
                       {"stroke", style.colour},
                       {"stroke-width", line},
                       {"stroke-linecap", "round"}});
  }
  svg.Empty("polyline", {{"class", "body"},
                         {"points", view.Points(chain)},
                         {"fill", "none"},
                         {"stroke", style.colour},
                         {"stroke-width", line},
                         {"stroke-linejoin", "round"},
                         {"stroke-linecap", "round"}});
  for (std::size_t i = 1; i + 1 < chain.size(); ++i) {
    svg.Empty("circle", {{"cx", Num(view.X(chain[i].x))},
                         {"cy", Num(view.Y(chain[i].y))},
                         {"r", Num(style.line_px * 0.9, 1)},
                         {"fill", "#ffffff"},
                         {"stroke", style.colour},
                         {"stroke-width", "1.2"}});
  }
  for (const std::string& c : w.contacts()) {
    auto it = w.points().find(c);
    if (it == w.points().end()) continue;
    const Point p = At(it->second);
    auto force = w.forces().find(c);
    if (style.force_scale > 0 && force != w.forces().end()) {
      const Point tip = {p.x + force->second.x() * style.force_scale,
                         p.y + force->second.y() * style.force_scale};
      svg.Empty("line", {{"class", "force"},
                         {"x1", Num(view.X(p.x))},
                         {"y1", Num(view.Y(p.y))},
                         {"x2", Num(view.X(tip.x))},
                         {"y2", Num(view.Y(tip.y))},
                         {"stroke", kForceColour},
                         {"stroke-width", "1.5"},
                         {"marker-end", "url(#force-head)"}});
    }
    svg.Empty("circle", {{"class", "contact"},
                         {"data-contact", c},
                         {"cx", Num(view.X(p.x))},
                         {"cy", Num(view.Y(p.y))},
                         {"r", Num(style.contact_px, 1)},
                         {"fill", kContactColour}});
  }
}

std::string PeakJoint(const v1::RecoveryWaypoint& w, const v1::RecoveryPlan& plan) {
  std::string best;
  double best_ratio = -1;
  std::map<std::string, double> tau(w.tau().begin(), w.tau().end());
  for (const auto& [joint, t] : tau) {
    auto limit = plan.torque_limits().find(joint);
    if (limit == plan.torque_limits().end() || limit->second <= 0) continue;
    const double r = std::abs(t) / limit->second;
    if (r > best_ratio) {
      best_ratio = r;
      best = joint;
    }
  }
  return best;
}

}  // namespace foothold::render
