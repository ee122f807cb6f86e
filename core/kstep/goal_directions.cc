#include "core/kstep/goal_directions.h"

#include <algorithm>
#include <cmath>

namespace foothold::kstep {

std::vector<double> IntoGoalDirections(const geometry::Surface& surface,
                                       const geometry::SurfacePoint& contact, const Goal& goal,
                                       const AngleWindow& cone) {
  const geometry::Vec2& p = contact.position;
  const geometry::Vec2 to_center = goal.center - p;
  const double distance = to_center.norm();
  if (distance <= goal.radius) return {};  // cannot happen: the disc is clear of the surface
  // Angles are unrolled next to the cone, so plain comparisons work.
  const double cone_mid = 0.5 * (cone.lo + cone.hi);
  auto near_cone = [&](double angle) {
    while (angle < cone_mid - kPi) angle += kTwoPi;
    while (angle > cone_mid + kPi) angle -= kTwoPi;
    return angle;
  };
  const double center = near_cone(DirectionAngle(to_center));
  const double half_width = std::asin(goal.radius / distance);
  const double lo = std::max(cone.lo, center - half_width);
  const double hi = std::min(cone.hi, center + half_width);
  if (lo > hi) return {};

  std::vector<double> out = {std::clamp(center, lo, hi), lo, hi, lo + kGoalNudge, hi - kGoalNudge};
  auto add_critical = [&](double angle) {
    angle = near_cone(angle);
    for (double nudged : {angle - kGoalNudge, angle + kGoalNudge}) {
      if (lo < nudged && nudged < hi) out.push_back(nudged);
    }
  };
  add_critical(DirectionAngle(contact.tangent));
  add_critical(DirectionAngle(-contact.tangent));
  for (const geometry::Loop& loop : surface.loops()) {
    if (loop.shape == geometry::LoopShape::kCircle) {
      const geometry::Vec2 w = loop.center - p;
      const double d = w.norm();
      if (d <= loop.radius * (1.0 + 1e-12)) continue;  // p is on it: its tangent is added
      const double tangent_offset = std::asin(loop.radius / d);
      add_critical(DirectionAngle(w) - tangent_offset);
      add_critical(DirectionAngle(w) + tangent_offset);
      continue;
    }
    for (const geometry::Vec2& vertex : loop.vertices) {
      if ((vertex - p).norm() > 1e-12) add_critical(DirectionAngle(vertex - p));
    }
  }
  out.erase(std::remove_if(out.begin(), out.end(), [&](double a) { return a < lo || a > hi; }),
            out.end());
  std::sort(out.begin(), out.end(), [&](double a, double b) {
    const double da = std::abs(a - center), db = std::abs(b - center);
    return da != db ? da < db : a < b;
  });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace foothold::kstep
