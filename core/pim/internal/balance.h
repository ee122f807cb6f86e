// Balanced candidates for SelectOptimal: move the centre of mass over a chosen horizontal
// position while the contacts stay where they are (contact constraints first, the centre of
// mass in their null space). A pose balanced over the support of all contacts but one is one
// that can let go of that contact: these candidates are what make quasi-static transitions —
// letting go of the hand to stand on the feet — exist in the map.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_BALANCE_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_BALANCE_H_

#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "core/ik/ik.h"
#include "core/robot/model.h"

namespace foothold::pim {

// Where to balance over a support running from lo to hi along world x: clear of its edges by a
// tenth of its width, and by more than the stability margin (by the margin plus a tenth of what
// the margin leaves), so that the balanced pose holds the margin. Nullopt when the support is
// narrower than twice the margin.
std::optional<std::pair<double, double>> BalanceWindow(double lo, double hi, double margin);

// From q (contacts already on their targets), move the centre of mass towards the middle of
// [lo, hi] with every target held, and stop once it is inside. Nullopt if it never gets there
// (the contacts leave it too little freedom) or the contacts drift off their targets.
std::optional<Eigen::VectorXd> BalanceOver(const robot::RobotModel& model,
                                           const std::vector<ik::PointTarget>& targets,
                                           const Eigen::VectorXd& q, double lo, double hi);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_BALANCE_H_
