// Reachable (thesis Alg. 2): is the straight path between two placements of one contact state
// resolvable — can the robot move from q to q' quasi-statically, keeping the state's contacts
// on the surface (the moving one sliding with kinetic friction), every pose feasible?
//
// Recursive bisection: stop when no designated point moves more than `resolution` between two
// checked poses; otherwise solve the IK at the midpoint placement from the mean configuration,
// require it feasible (and Slidable when a contact slides), and require progress (the midpoint
// closer than `contraction` times the distance to both ends: a jump to another IK branch fails).
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_REACHABLE_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_REACHABLE_H_

#include <Eigen/Core>
#include <vector>

#include "core/common/termination.h"
#include "core/pim/internal/placement.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/torque_need.h"

namespace foothold::pim {

struct ReachParams {
  double resolution = 0.02;  // m
  double contraction = 0.9;  // Alg. 2's c
  int max_depth = 10;
  // Record the poses' TorqueNeeds (map building). Queries only need the verdict.
  bool record_needs = true;
};

struct Motion {
  std::vector<Eigen::VectorXd> path;  // intermediate poses, in order
  TorqueNeed need;                    // over every pose, the end poses included
  double travel = 0.0;                // the most any designated point moves overall
};

// The mean of two configurations, the base pitch taken the short way round.
Eigen::VectorXd Halfway(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

class MotionChecker {
 public:
  // Once `stop` says stop, Reachable answers false at once (the caller checks `stop` and
  // discards what it built). `poses` and `stop` must outlive this.
  MotionChecker(const PoseChecker& poses, ReachParams params,
                const Termination& stop = Termination::Never())
      : poses_(&poses), params_(params), stop_(&stop) {}

  const PoseChecker& poses() const { return *poses_; }
  const ReachParams& params() const { return params_; }

  // Alg. 2 from (a, qa) to (b, qb); `slide` names the contact that slides (or none).
  // The end poses must already be feasible in the state.
  bool Reachable(const Placement& a, const Placement& b, const Eigen::VectorXd& qa,
                 const Eigen::VectorXd& qb, Slide slide, Motion* motion) const;

 private:
  bool Feasible(const Eigen::VectorXd& q, ContactState state, Slide slide, Motion* motion) const;
  bool Bisect(const Placement& a, const Placement& b, const Eigen::VectorXd& qa,
              const Eigen::VectorXd& qb, Slide slide, int depth, Motion* motion) const;

  const PoseChecker* poses_;
  ReachParams params_;
  const Termination* stop_;
};

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_REACHABLE_H_
