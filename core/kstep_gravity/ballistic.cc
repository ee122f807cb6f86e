#include "core/kstep_gravity/ballistic.h"

#include <cmath>

namespace foothold::kstep_gravity::internal {

std::vector<Launch> LaunchesThrough(const Vec2& from, const Vec2& to, double speed,
                                    const Vec2& gravity) {
  const Vec2 d = to - from;
  const double d2 = d.squaredNorm();
  if (!(d2 > 0.0) || !(speed > 0.0)) return {};
  if (gravity.x() == 0.0 && gravity.y() == 0.0) {
    const double length = d.norm();
    return {Launch{d * (speed / length), length / speed}};
  }
  const double g2 = gravity.squaredNorm();
  const double b = d.dot(gravity) + speed * speed;
  const double disc = b * b - g2 * d2;
  if (disc < 0.0 || b <= 0.0) return {};
  const double root = std::sqrt(disc);
  std::vector<double> taus = {2.0 * d2 / (b + root)};
  if (root > 0.0) taus.push_back((b + root) / (0.5 * g2));
  std::vector<Launch> launches;
  for (double tau : taus) {
    const double t = std::sqrt(tau);
    if (!(t > 0.0) || !std::isfinite(t)) continue;
    launches.push_back(Launch{(d - (0.5 * tau) * gravity) / t, t});
  }
  return launches;
}

}  // namespace foothold::kstep_gravity::internal
