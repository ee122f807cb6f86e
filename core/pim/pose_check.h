// Feasible(q) of the recovery planner (thesis 4.3.1) for one contact state, and the torque needs
// the map records: joint limits, the contacts of the state on the surface, the body touching the
// surface only at designated points, and static equilibrium within the friction cones and the
// build's torque limits.
#ifndef FOOTHOLD_CORE_PIM_POSE_CHECK_H_
#define FOOTHOLD_CORE_PIM_POSE_CHECK_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/surface.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/contact_state.h"
#include "core/pim/torque_need.h"
#include "core/robot/model.h"
#include "core/statics/equilibrium.h"

namespace foothold::pim {

// A contact sliding along the surface during a motion (kinetic friction, thesis Alg. 2).
// Several contacts slide together when they are fixed on one link (the heel and toe of a foot).
struct Slide {
  ContactState contacts = 0;  // 0: nothing slides
  int direction = 0;          // +1: towards increasing arc length, -1: decreasing

  Slide Reversed() const { return {contacts, -direction}; }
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

  PoseChecker(const robot::RobotModel& model, const geometry::Surface& surface,
              Eigen::VectorXd build_limits);

  const robot::RobotModel& model() const { return *model_; }
  const geometry::Surface& surface() const { return *surface_; }
  const Eigen::VectorXd& build_limits() const { return build_limits_; }

  // Everything but the statics: joint limits, the state's contacts on the surface, no
  // penetration. Empty string when fine, else the reason.
  std::string CheckGeometry(const kinematics::Kinematics& k, ContactState state) const;

  // Full check under the build limits, with the needs for masks when feasible.
  PoseVerdict Check(const Eigen::VectorXd& q, ContactState state, Slide slide = {}) const;
  // The same verdict without the needs (one LP instead of one per cap and joint); `ratio` gets
  // the pose's min-max torque ratio under the build limits when feasible.
  bool Feasible(const Eigen::VectorXd& q, ContactState state, Slide slide = {},
                double* ratio = nullptr, std::string* reason = nullptr) const;

  // Exact statics under other limits (a query's mask), with torques and forces.
  statics::EquilibriumResult Solve(const Eigen::VectorXd& q, ContactState state,
                                   const Eigen::VectorXd& limits, Slide slide = {}) const;
  bool FeasibleUnder(const Eigen::VectorXd& q, ContactState state, const Eigen::VectorXd& limits,
                     Slide slide = {}) const;

  // The most any designated point (joints, chain ends, contacts) moves between two poses.
  double Travel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;

  // Designated contacts of q within kContactTolerance of the surface.
  ContactState Touching(const Eigen::VectorXd& q) const;

 private:
  std::vector<statics::ActiveContact> ActiveContacts(const kinematics::Kinematics& k,
                                                     ContactState state, Slide slide) const;
  std::vector<Eigen::Vector2d> DesignatedPoints(const Eigen::VectorXd& q) const;

  const robot::RobotModel* model_;
  const geometry::Surface* surface_;
  Eigen::VectorXd build_limits_;
};

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_POSE_CHECK_H_
