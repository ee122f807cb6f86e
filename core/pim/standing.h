// Standing poses for a map to hold: the least-torque pose of the feet-only state leans as far as
// balance allows (without an ankle, on a slope the body leans into it), so upright ones are
// made on purpose. The feet are placed on the ground (at the anchor's home on a straight profile,
// along the lattice on a curved one), the joints between the feet and the upright link run over
// a grid, the joint under the upright link turns it vertical, the joints above it over a coarse
// grid; what is statically feasible and satisfies the standing predicate is kept.
#ifndef FOOTHOLD_CORE_PIM_STANDING_H_
#define FOOTHOLD_CORE_PIM_STANDING_H_

#include <vector>

#include <Eigen/Core>

#include "core/geometry/surface.h"
#include "core/pim/query.h"
#include "core/robot/model.h"

namespace foothold::pim {

std::vector<Eigen::VectorXd> StandingPoses(const robot::RobotModel& model,
                                           const geometry::Surface& surface,
                                           const StandingGoal& standing, double step,
                                           int per_place = 4);

// The pose part of StandingGoal: the upright link within its tolerance of vertical and the
// height point high enough (the contact state is checked separately).
bool UprightAndHigh(const robot::RobotModel& model, const geometry::Surface& surface,
                    const StandingGoal& standing, const Eigen::VectorXd& q);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_STANDING_H_
