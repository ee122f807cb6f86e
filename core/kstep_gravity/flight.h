// A ballistic flight against the surface and the goal, in closed form (polynomial.h).
//
// Against an edge, the flight's signed distance to the edge's line is a quadratic in time;
// against a circle, the squared distance to its centre is a quartic. Every test below reads
// those polynomials on a time interval: no stepping along the flight.
#ifndef FOOTHOLD_CORE_KSTEP_GRAVITY_FLIGHT_H_
#define FOOTHOLD_CORE_KSTEP_GRAVITY_FLIGHT_H_

#include <optional>

#include "core/geometry/surface.h"
#include "core/kstep/map.h"

namespace foothold::kstep_gravity::internal {

using geometry::Vec2;

struct FlightHit {
  double time = 0.0;
  geometry::SurfacePoint point;  // where the flight meets the surface, with its normal
};

// The first time t > t_min at which x(t) = origin + velocity t + gravity t^2/2 meets the
// surface, or nullopt if it never does (an open surface). For gravity 0 this is
// Surface::RayCast (distance over speed). Precondition: velocity != 0 or gravity != 0.
std::optional<FlightHit> FirstContact(const geometry::Surface& surface, const Vec2& origin,
                                      const Vec2& velocity, const Vec2& gravity, double t_min);

// Whether the flight from `origin` for `duration` keeps off the surface, with the same
// conventions as Surface::SegmentInFreeSpace: the first and last kSegmentEndTrim of path
// (in time: over the speed at each end) are not looked at, the rest stays farther than
// kSegmentTouchEps from every edge and circle (within a band of that width about an edge's
// line and its extent), and the flight's middle is on the free side of every closed loop.
bool FlightInFreeSpace(const geometry::Surface& surface, const Vec2& origin, const Vec2& velocity,
                       const Vec2& gravity, double duration);

// The first time in [0, duration] at which the flight meets the closed goal disc; nullopt if
// it does not.
std::optional<double> GoalEntryTime(const Vec2& origin, const Vec2& velocity, const Vec2& gravity,
                                    double duration, const kstep::Goal& goal);

}  // namespace foothold::kstep_gravity::internal

#endif  // FOOTHOLD_CORE_KSTEP_GRAVITY_FLIGHT_H_
