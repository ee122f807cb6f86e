// From a path of checked steps to the plan's waypoints: densified so that no designated point
// moves more than the resolution between consecutive waypoints (each inserted pose by Alg. 2's
// IK bisection within the step's contact state), and every waypoint's statics solved under the
// query's limits, with its torques and contact forces.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_DENSIFY_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_DENSIFY_H_

#include <functional>
#include <vector>

#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/query.h"
#include "core/pim/internal/sampling.h"
#include "core/pim/internal/steering.h"

namespace foothold::pim {

struct Densified {
  static constexpr int kOk = -2;
  static constexpr int kStartFails = -1;
  static constexpr int kGaveUp = -3;  // `give_up` said stop (a deadline)
  // kOk, kStartFails, kGaveUp, or the map edge whose motion failed at this resolution.
  int failed_edge = kOk;
  std::vector<Waypoint> waypoints;
};

// `poses` checks under the query's limits; `give_up` is polled between steps.
Densified Densify(const std::vector<Step>& steps, const PoseChecker& poses,
                  const ContactGeometry& geometry, double resolution,
                  const std::function<bool()>& give_up);

// The plan's summary from its waypoints: the contact-state sequence, contact changes, length,
// peak torque ratio per joint under `limits` and the smallest waypoint margin.
void Summarize(const PoseChecker& poses, const Eigen::VectorXd& limits, RecoveryPlan& plan);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_DENSIFY_H_
