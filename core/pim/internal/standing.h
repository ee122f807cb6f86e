// Standing poses for a map to hold: the least-torque pose of the feet-only state leans as far as
// balance allows (without an ankle, on a slope the body leans into it), so upright ones are
// made on purpose. The feet are placed on the ground (at the anchor's home on a straight profile,
// along the lattice on a curved one), the joints between the feet and the upright link run over
// a grid, the joint under the upright link turns it vertical, the joints above it over a coarse
// grid; what is statically feasible with standing.support_margin as its stability margin and
// satisfies the standing predicate is kept.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_STANDING_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_STANDING_H_

#include <Eigen/Core>
#include <numbers>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/pim/contact_state.h"
#include "core/pim/recovery_query.h"
#include "core/robot/model.h"

namespace foothold::pim {

// The reference pose StandingFor measures: joints at 0 (clamped into their limits), the base
// turned so that the feet are level, the lowest foot at the origin.
Eigen::VectorXd ReferencePose(const robot::RobotModel& model, ContactState feet);

std::vector<Eigen::VectorXd> StandingPoses(const robot::RobotModel& model,
                                           const geometry::Surface& surface,
                                           const StandingGoal& standing, double step,
                                           int per_place = 4);

// The support part of StandingGoal: the centre of mass lies between the feet along world x
// (gravity is vertical) by at least standing.support_margin.
bool CentredOverFeet(const robot::RobotModel& model, const StandingGoal& standing,
                     const Eigen::VectorXd& q);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_STANDING_H_
