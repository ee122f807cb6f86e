// An independent check of a recovery plan, from kinematics alone: every waypoint's static
// equation with the plan's own torques and forces, friction cones, torque limits, contacts on
// the ground, no penetration, one contact change at a time, the stated resolution; its
// stability margin re-solved on a robot whose link masses are displaced (a model built for the
// purpose, solved with Clp, not the planner's dense simplex or its gravity-shift formula); and
// a standing end pose with its centre of mass inside the feet by the margin.
#ifndef FOOTHOLD_TESTS_PIM_PLAN_CHECKER_H_
#define FOOTHOLD_TESTS_PIM_PLAN_CHECKER_H_

#include <Eigen/Core>

#include "core/geometry/surface.h"
#include "core/pim/internal/query.h"
#include "core/robot/model.h"

namespace foothold::pim {

struct PlanClaims {
  Eigen::VectorXd limits;    // the query's torque limits
  double resolution = 0.02;  // m
  double margin = 0.0;       // the stability margin every waypoint must hold, m
  StandingGoal standing;     // the end pose (support_margin is taken from `margin`)
};

// GoogleTest expectations on `plan` from `start` (the pose asked, before settling: the plan's
// first waypoint must be its settled pose, within the settle report's move).
void ExpectValidPlan(const RecoveryPlan& plan, const robot::RobotModel& model,
                     const geometry::Surface& ground, const Eigen::VectorXd& start,
                     const PlanClaims& claims);

// Whether pose `w` stays in equilibrium under `limits` with every link's centre of mass moved
// by `shift` along world x (a displaced model solved with Clp).
bool HoldsDisplaced(const robot::RobotModel& model, const geometry::Surface& ground,
                    const Waypoint& w, const Eigen::VectorXd& limits, double shift);

}  // namespace foothold::pim

#endif  // FOOTHOLD_TESTS_PIM_PLAN_CHECKER_H_
