// From a path of checked steps to the plan's waypoints: densified so that no designated point
// moves more than the resolution between consecutive waypoints (each inserted pose by Alg. 2's
// IK bisection within the step's contact state), and every waypoint's statics solved under the
// query's limits, with its torques and contact forces.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_DENSIFY_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_DENSIFY_H_

#include <vector>

#include "core/common/termination.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/query.h"
#include "core/pim/internal/sampling.h"
#include "core/pim/internal/steering.h"

namespace foothold::pim {

struct Densified {
  enum class Outcome {
    kOk,          // `waypoints` is the plan
    kStartFails,  // the start (or a steering step) fails its statics at this resolution
    kEdgeFails,   // the motion of map edge `failed_edge` fails at this resolution
    kStopped,     // `stop` said stop: the caller answers with its status
  };
  Outcome outcome = Outcome::kOk;
  int failed_edge = -1;  // with kEdgeFails
  std::vector<Waypoint> waypoints;
};

// `poses` checks under the query's limits; `stop` is polled between steps and inside each
// motion's bisection. `stop` must outlive the call.
Densified Densify(const std::vector<Step>& steps, const PoseChecker& poses,
                  const ContactGeometry& geometry, double resolution, const Termination& stop);

// The plan's summary from its waypoints: the contact-state sequence, contact changes, length,
// peak torque ratio per joint under `limits` and the smallest waypoint margin.
void Summarize(const PoseChecker& poses, const Eigen::VectorXd& limits, RecoveryPlan& plan);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_DENSIFY_H_
