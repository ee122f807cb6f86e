// Ballistic flights: where a launch goes, and the launches that hit a given point.
#ifndef FOOTHOLD_CORE_KSTEP_GRAVITY_BALLISTIC_H_
#define FOOTHOLD_CORE_KSTEP_GRAVITY_BALLISTIC_H_

#include <array>

#include "core/geometry/primitives.h"

namespace foothold::kstep_gravity::internal {

using geometry::Vec2;

struct Launch {
  Vec2 velocity = Vec2::Zero();
  double time = 0.0;  // flight time to the target
};

inline Vec2 PositionAt(const Vec2& origin, const Vec2& velocity, const Vec2& gravity, double t) {
  return origin + t * velocity + (0.5 * t * t) * gravity;
}
inline Vec2 VelocityAt(const Vec2& velocity, const Vec2& gravity, double t) {
  return velocity + t * gravity;
}

// The launches from `from` at speed `speed` > 0 whose parabola passes through `to` != from:
// at most two, the shorter flight first. With x(T) = to, u = (d - g T^2/2) / T and |u| = speed
// give a quadratic in tau = T^2: |g|^2/4 tau^2 - (d.g + v^2) tau + |d|^2 = 0. The small root
// is taken in the form 2|d|^2 / (b + sqrt(disc)), exact as g -> 0; for g = 0 exactly the one
// launch is the straight line, T = |d| / v. A double root (the target on the envelope of
// reachable points) gives one launch.
struct Launches {
  std::array<Launch, 2> launch;
  int size = 0;
};
Launches LaunchesThrough(const Vec2& from, const Vec2& to, double speed, const Vec2& gravity);

}  // namespace foothold::kstep_gravity::internal

#endif  // FOOTHOLD_CORE_KSTEP_GRAVITY_BALLISTIC_H_
