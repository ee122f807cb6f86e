// Feasible(q) of the recovery planner (thesis 4.3.1) for one contact state, and the torque needs
// the map records: joint limits, the contacts of the state on the surface, the body touching the
// surface only at designated points, and static equilibrium within the friction cones and the
// build's torque limits, kept with a stability margin (core/statics/margin.h): the pose must
// stay in equilibrium with its centre of mass displaced horizontally by up to the margin.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_POSE_CHECK_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_POSE_CHECK_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/surface.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/named_points.h"
#include "core/pim/contact_state.h"
#include "core/pim/internal/torque_need.h"
#include "core/pim/recovery_query.h"
#include "core/robot/model.h"
#include "core/statics/equilibrium.h"

namespace foothold::pim {

// The statics of one waypoint: what the robot applies, and how much margin it keeps.
struct PoseStatics {
  bool feasible = false;                   // geometry, equilibrium, and the checker's margin held
  std::string reason;                      // why not
  statics::EquilibriumResult equilibrium;  // the undisplaced pose: its torques and forces
  // The largest horizontal displacement of the centre of mass the pose survives in
  // equilibrium under the limits, m, up to PoseChecker::kMarginCap.
  double margin = 0.0;
};

struct PoseVerdict {
  bool feasible = false;
  std::string reason;
  TorqueNeed need;  // filled when feasible
};

class PoseChecker {
 public:
  // Contacts closer than this to the surface count as touching (m).
  static constexpr double kContactTolerance = 1e-6;
  // Margins are measured up to this (m): a pose lying on the ground survives any plausible push.
  static constexpr double kMarginCap = 1.0;

  // `margin` (m, >= 0) is the stability margin every statics verdict of this checker keeps.
  PoseChecker(const robot::RobotModel& model, const geometry::Surface& surface,
              Eigen::VectorXd build_limits, double margin = 0.0);

  const robot::RobotModel& model() const { return *model_; }
  const geometry::Surface& surface() const { return *surface_; }
  const Eigen::VectorXd& build_limits() const { return build_limits_; }
  double margin() const { return margin_; }

  // Everything but the statics: joint limits, the state's contacts on the surface, no
  // penetration. Empty string when fine, else the reason.
  std::string CheckGeometry(const kinematics::Kinematics& k, ContactState state) const;

  // Full check under the build limits, with the needs for masks when feasible.
  PoseVerdict Check(const Eigen::VectorXd& q, ContactState state, Slide slide = {}) const;
  // The same verdict without the needs (one LP instead of one per cap and joint); `ratio` gets
  // the pose's min-max torque ratio under the build limits when feasible.
  bool Feasible(const Eigen::VectorXd& q, ContactState state, Slide slide = {},
                double* ratio = nullptr, std::string* reason = nullptr) const;

  // Exact statics under other limits (a query's mask), for a waypoint: the undisplaced pose's
  // torques and forces (what the robot applies) and the margin it keeps; feasible only when
  // that margin is at least this checker's. Four LPs (the min-max solution and its
  // refinement, the largest displacement each way).
  PoseStatics Solve(const Eigen::VectorXd& q, ContactState state, const Eigen::VectorXd& limits,
                    Slide slide = {}) const;
  bool FeasibleUnder(const Eigen::VectorXd& q, ContactState state, const Eigen::VectorXd& limits,
                     Slide slide = {}) const;
  // What holding this checker's margin asks of `limits`: the equilibrium (min-max torque
  // ratio, limiting joint) of the margin end that needs the most; the undisplaced pose when
  // the margin is 0. Geometry failures come back infeasible with their reason.
  statics::EquilibriumResult HardestEnd(const Eigen::VectorXd& q, ContactState state,
                                        const Eigen::VectorXd& limits, Slide slide = {}) const;

  // The most any designated point (joints, chain ends, contacts: kinematics::NamedPoints)
  // moves between two poses.
  double Travel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  const kinematics::NamedPoints& points() const { return points_; }

  // Designated contacts of q within kContactTolerance of the surface.
  ContactState Touching(const Eigen::VectorXd& q) const;

 private:
  std::vector<statics::ActiveContact> ActiveContacts(const kinematics::Kinematics& k,
                                                     ContactState state, Slide slide) const;
  // `reason` of margin end `end`, saying which displacement failed.
  std::string EndReason(int end, const std::string& reason) const;

  const robot::RobotModel* model_;
  const geometry::Surface* surface_;
  Eigen::VectorXd build_limits_;
  double margin_ = 0.0;
  kinematics::NamedPoints points_;
};

// Arc length along the surface of each active contact of q in `state`, in chain order.
std::vector<double> ArcLengths(const PoseChecker& poses, const Eigen::VectorXd& q,
                               ContactState state);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_POSE_CHECK_H_
