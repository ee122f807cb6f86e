// An independent check of gravity plans: every flight is re-integrated with a numerical ODE
// solver (classical RK4, fixed small steps, x'' = g) and its events located by bisection on
// the surface's signed distance and on the distance to the goal: a different method from the
// map's closed-form intersections. Nothing of core/kstep_gravity is used but its public types.
#ifndef FOOTHOLD_TESTS_KSTEP_GRAVITY_ODE_CHECKER_H_
#define FOOTHOLD_TESTS_KSTEP_GRAVITY_ODE_CHECKER_H_

#include <string>
#include <vector>

#include "core/geometry/surface.h"
#include "core/kstep_gravity/map.h"

namespace foothold::kstep_gravity::testing {

struct OdeFlight {
  double contact_time = -1.0;  // first time the flight leaves free space (< 0: never, in range)
  double goal_time = -1.0;     // first time it meets the goal disc (< 0: never, in range)
  geometry::Vec2 end = geometry::Vec2::Zero();  // position at `duration`
  geometry::Vec2 end_velocity = geometry::Vec2::Zero();
  double min_clearance = 0.0;  // least signed distance between the ends' trims
};

// Integrates from (origin, velocity) for `duration`; events searched on [0, duration + pad].
OdeFlight Integrate(const geometry::Surface& surface, const MapParams& params,
                    const geometry::Vec2& origin, const geometry::Vec2& velocity, double duration);

// Empty if the plan passes: flights chain, each is free until its end (which lies on the
// surface, or in the goal for the last), contacts obey theta_max and dv_max with a bin speed
// (every flight after the first), and the numbers match the integration.
std::string CheckPlanByOde(const Map& map, const geometry::Vec2& start,
                           const geometry::Vec2& velocity, const Plan& plan);

// Empty if a map trajectory, re-integrated, flies free from its point to its target in its
// flight time, and meets the goal exactly when k = 0.
std::string CheckTrajectoryByOde(const Map& map, int id);

}  // namespace foothold::kstep_gravity::testing

#endif  // FOOTHOLD_TESTS_KSTEP_GRAVITY_ODE_CHECKER_H_
