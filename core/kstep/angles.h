// Directions as angles, and the reachability window of a contact (thesis 5.3.2).
//
// r_pi -> r_ij is reachable when the outgoing direction lies within theta of the mirror
// reflection v - 2(v.n)n of the incoming direction v about the normal n at point i. We
// represent a direction by its atan2 angle in [-pi, pi], the reflection as an angle map
// (MirrorAngle), and the reachable set by the window
// [reflected - theta, reflected + theta], which may stick out of [-pi, pi] by up to theta
// (theta < pi/2), so an outgoing angle a is tested as a - 2pi, a and a + 2pi.
//
// Every reachability decision in core/kstep (build, descent, query) goes through these few
// functions with the same operands, so all of them agree bit for bit, even on ties.
#ifndef FOOTHOLD_CORE_KSTEP_ANGLES_H_
#define FOOTHOLD_CORE_KSTEP_ANGLES_H_

#include <cmath>
#include <numbers>

#include "core/geometry/surface.h"

namespace foothold::kstep {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Angle of a non-zero direction, in [-pi, pi].
inline double DirectionAngle(const geometry::Vec2& d) { return std::atan2(d.y(), d.x()); }

// Mirror reflection of v about the unit normal n.
inline geometry::Vec2 Reflect(const geometry::Vec2& v, const geometry::Vec2& n) {
  return v - 2.0 * v.dot(n) * n;
}

// The outgoing angles reachable after one contact.
struct AngleWindow {
  double lo = 0.0;
  double hi = 0.0;
  bool Contains(double angle) const { return lo <= angle && angle <= hi; }
};

// Copy `copy` in {0, 1, 2} of an angle on the unrolled circle: a - 2pi, a, a + 2pi.
inline double UnrolledAngle(double angle, int copy) { return angle + (copy - 1) * kTwoPi; }

// The reflection about a unit normal n maps a direction at angle a to the angle
// MirrorAngle(n) - a (reflecting across the tangent line at angle atan2(n) - pi/2).
inline double MirrorAngle(const geometry::Vec2& normal) {
  return 2.0 * DirectionAngle(normal) - kPi;
}

// The mirror reflection of a direction at angle `incoming_angle` about a contact whose
// normal has MirrorAngle `mirror`, in [-pi, pi].
inline double ReflectedAngle(double incoming_angle, double mirror) {
  double reflected = mirror - incoming_angle;  // in [-4pi, 2pi]
  while (reflected > kPi) reflected -= kTwoPi;
  while (reflected < -kPi) reflected += kTwoPi;
  return reflected;
}

// Window of outgoing angles reachable when arriving at angle `incoming_angle` at a contact
// whose normal has MirrorAngle `mirror`, with deviation limit `theta`.
inline AngleWindow ReachWindow(double incoming_angle, double mirror, double theta) {
  const double reflected = ReflectedAngle(incoming_angle, mirror);
  return {reflected - theta, reflected + theta};
}

// True if the outgoing angle (in [-pi, pi]) lies in the window.
inline bool InWindow(const AngleWindow& window, double angle) {
  for (int copy = 0; copy < 3; ++copy) {
    if (window.Contains(UnrolledAngle(angle, copy))) return true;
  }
  return false;
}

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_ANGLES_H_
