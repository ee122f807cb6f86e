#include "core/kstep_gravity/ballistic.h"

#include <cmath>

namespace foothold::kstep_gravity::internal {

Launches LaunchesThrough(const Vec2& from, const Vec2& to, double speed, const Vec2& gravity) {
  const Vec2 d = to - from;
  const double d2 = d.squaredNorm();
  Launches out;
  if (!(d2 > 0.0) || !(speed > 0.0)) return out;
  if (gravity.x() == 0.0 && gravity.y() == 0.0) {
    const double length = d.norm();
    out.launch[out.size++] = Launch{d * (speed / length), length / speed};
    return out;
  }
  const double g2 = gravity.squaredNorm();
  const double b = d.dot(gravity) + speed * speed;
  const double disc = b * b - g2 * d2;
  if (disc < 0.0 || b <= 0.0) return out;
  const double root = std::sqrt(disc);
  const double taus[2] = {2.0 * d2 / (b + root), (b + root) / (0.5 * g2)};
  for (int i = 0; i < (root > 0.0 ? 2 : 1); ++i) {
    const double t = std::sqrt(taus[i]);
    if (!(t > 0.0) || !std::isfinite(t)) continue;
    out.launch[out.size++] = Launch{(d - (0.5 * taus[i]) * gravity) / t, t};
  }
  return out;
}

}  // namespace foothold::kstep_gravity::internal
