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
#include "core/robot/model.h"

namespace foothold::pim {

// "Standing": only the feet in contact, one link upright, one point high enough, the centre of
// mass inside the feet.
struct StandingGoal {
  ContactState feet = 0;
  int upright_link = 0;
  // The upright link's frame angle when the robot stands upright (its reference pose), rad;
  // standing means the link within `upright_tolerance` of it.
  double upright_angle = 0.0;
  double upright_tolerance = 10.0 * std::numbers::pi / 180.0;  // rad
  int height_point = 0;     // a contact index whose height above the ground is tested
  double min_height = 0.4;  // m
  // The centre of mass must lie inside the feet's support (between them along world x) by at
  // least this much, m. The planner sets it to the query's stability margin.
  double support_margin = 0.0;
};

// The standing goal of a robot, from its chain. Which parts: with contacts "heel", "toe",
// "hip" and a link "torso" (skeleton5's names), the feet heel and toe, the torso upright, the
// hip as the height point; for any other robot the feet are the two lowest contacts of the base
// link (in its own frame), the upright link the heaviest, the height point the contact nearest the
// upright link's origin. How much: in the robot's reference pose (ReferencePose: its joints at
// 0, standing upright by the URDF convention) the upright angle is the upright link's angle and
// the minimum height 0.8 of the height point's height (skeleton5: 0.4 m).
// FAILED_PRECONDITION when the base link holds fewer than two contacts.
absl::StatusOr<StandingGoal> StandingFor(const robot::RobotModel& model);

// The reference pose StandingFor measures: joints at 0 (clamped into their limits), the base
// turned so that the feet are level, the lowest foot at the origin.
Eigen::VectorXd ReferencePose(const robot::RobotModel& model, ContactState feet);

std::vector<Eigen::VectorXd> StandingPoses(const robot::RobotModel& model,
                                           const geometry::Surface& surface,
                                           const StandingGoal& standing, double step,
                                           int per_place = 4);

// The pose part of StandingGoal: the upright link within its tolerance of vertical and the
// height point high enough (the contact state is checked separately).
bool UprightAndHigh(const robot::RobotModel& model, const geometry::Surface& surface,
                    const StandingGoal& standing, const Eigen::VectorXd& q);

// The support part of StandingGoal: the centre of mass lies between the feet along world x
// (gravity is vertical) by at least standing.support_margin.
bool CentredOverFeet(const robot::RobotModel& model, const StandingGoal& standing,
                     const Eigen::VectorXd& q);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_STANDING_H_
