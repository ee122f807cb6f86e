// Balanced candidates for SelectOptimal: move the centre of mass over a chosen horizontal
// position while the contacts stay where they are (contact constraints first, the centre of
// mass in their null space). A pose balanced over the support of all contacts but one is one
// that can let go of that contact: these candidates are what make quasi-static transitions —
// letting go of the hand to stand on the feet — exist in the map.
#ifndef FOOTHOLD_CORE_PIM_BALANCE_H_
#define FOOTHOLD_CORE_PIM_BALANCE_H_

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/ik/ik.h"
#include "core/robot/model.h"

namespace foothold::pim {

// From q (contacts already on their targets), move the centre of mass towards the middle of
// [lo, hi] with every target held, and stop once it is inside. Nullopt if it never gets there
// (the contacts leave it too little freedom) or the contacts drift off their targets.
std::optional<Eigen::VectorXd> BalanceOver(const robot::RobotModel& model,
                                           const std::vector<ik::PointTarget>& targets,
                                           const Eigen::VectorXd& q, double lo, double hi);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_BALANCE_H_
