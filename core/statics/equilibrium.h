// Static equilibrium with friction cones and torque limits (thesis 4.3.1):
//
//   G(q) = tau + sum_i J_i(q)^T f_i,   f_i in FC_i,   |tau_j| <= tau_max_j,
//
// where the three floating-base rows carry no actuator (tau = 0 there). In the plane a friction
// cone is exact with two edges, n +- mu t (n the surface normal into free space at the contact,
// t the tangent), so f_i = a_i (n + mu t) + b_i (n - mu t) with a_i, b_i >= 0. The torques are
// eliminated (tau = G - J^T f on the joint rows) and one LP minimises r, the worst torque ratio
// max_j |tau_j| / tau_max_j. The pose is feasible iff r <= 1.
//
// Torque-limit masks: `required_torque` is |tau| of the min-max-ratio solution (refined to the
// least sum of ratios, see EquilibriumOptions::refine). Any limits
// >= required_torque (per joint) are certainly feasible with that same solution, but smaller
// limits on some joints may still be feasible with a different force distribution; when a mask
// lowers a limit below required_torque, ask FeasibleUnderLimits (one more small LP).
#ifndef FOOTHOLD_CORE_STATICS_EQUILIBRIUM_H_
#define FOOTHOLD_CORE_STATICS_EQUILIBRIUM_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/kinematics/kinematics.h"
#include "core/statics/lp.h"

namespace foothold::statics {

using robot::Vec2;

// A designated contact point that is touching the surface.
struct ActiveContact {
  int contact = 0;              // index into RobotModel::contacts()
  Vec2 normal = Vec2::UnitY();  // unit surface normal into free space
  double friction = 0.6;        // Coulomb coefficient (static and kinetic)
  // 0: sticking. +1 / -1: sliding along +t / -t, where t = (n.z, -n.x) is the surface tangent
  // in the direction of increasing arc length (geometry's convention). A sliding contact's force
  // lies on the cone edge opposing the motion (kinetic friction): f = a (n - slide * mu t).
  int slide = 0;
};

enum class Verdict {
  kFeasible,
  kNoContacts,  // nothing supports the robot
  kSupport,     // no contact forces, however much friction, balance gravity: centre of mass
                // outside the support
  kFriction,    // balance needs more friction than the surface has
  kTorque,      // balance exists but needs more torque than the limits allow
  kNoBalance,   // no balance within the cones and zero-torque joints (options.explain off)
  kInvalid,     // the request itself is inconsistent (e.g. a slide direction normal to the
                // surface)
};

struct EquilibriumResult {
  bool feasible = false;
  Verdict verdict = Verdict::kNoContacts;
  std::string reason;  // empty when feasible
  // Minimised worst torque ratio max_j |tau_j| / limit_j over joints with a positive finite
  // limit; +inf when no balance exists at all.
  double max_torque_ratio = 0.0;
  int limiting_joint = -1;          // a joint attaining max_torque_ratio, or -1
  Eigen::VectorXd torque;           // tau of the solution (num_joints); empty if no balance
  Eigen::VectorXd required_torque;  // |tau|
  std::vector<Vec2> forces;         // world contact force on the robot, per active contact
};

struct EquilibriumOptions {
  LpBackend backend = LpBackend::kDenseSimplex;
  // On failure, spend up to two more LPs to tell support from friction from torque.
  bool explain = true;
  // The min-max solution is rarely unique: the joints that do not set the worst ratio, and
  // internal squeezing between contacts, are arbitrary at a vertex of the LP. With `refine`, one
  // more LP keeps the worst ratio at its minimum and minimises the sum of the ratios (plus a
  // negligible weight on the total force). That lowers the joints that do not set the worst
  // ratio and removes needless squeeze from the forces; a single joint is not necessarily at
  // its own least torque (MinimumTorque answers that).
  bool refine = true;
};

// The LP data of one configuration and contact set, reusable across torque limits. It keeps a
// pointer to the model (k.model()), which must outlive it; limit vectors have num_joints entries.
class StaticsProblem {
 public:
  StaticsProblem(const kinematics::Kinematics& k, std::vector<ActiveContact> contacts);

  const std::vector<ActiveContact>& contacts() const { return contacts_; }
  int num_joints() const { return static_cast<int>(gravity_.size()) - robot::kBaseDofs; }
  int num_force_vars() const { return static_cast<int>(edges_.size()); }

  // limits: per joint, >= 0; +inf means unlimited, 0 means the joint must carry no torque.
  EquilibriumResult Solve(const Eigen::VectorXd& limits,
                          const EquilibriumOptions& options = {}) const;
  // Fast yes/no for a torque-limit mask: one LP, no explanation.
  bool FeasibleUnderLimits(const Eigen::VectorXd& limits,
                           LpBackend backend = LpBackend::kDenseSimplex) const;
  // The least |tau_joint| over all equilibria whose other joints k stay within limits[k]
  // (limits[joint] is ignored): what joint `joint` needs when the others may help up to their
  // limits. +inf when no such equilibrium exists. One LP (see minimum_torque.cc).
  double MinimumTorque(int joint, const Eigen::VectorXd& limits,
                       LpBackend backend = LpBackend::kDenseSimplex) const;

  // The same problem with every link's centre of mass displaced by `delta` along world x
  // (kinematics::Kinematics::GravityShiftRate): one end of a stability margin (margin.h).
  StaticsProblem WithComShift(double delta) const;
  // The largest displacement in [0, cap] along `sign` x (+1 or -1) at which the pose still has
  // an equilibrium within the cones and `limits`; nullopt when there is none in [0, cap]. One
  // LP with the displacement as a variable (margin.cc). It measures a margin only when the
  // undisplaced pose balances (statics::LargestMargin checks that first).
  std::optional<double> LargestComShift(int sign, const Eigen::VectorXd& limits, double cap,
                                        LpBackend backend = LpBackend::kDenseSimplex) const;

 private:
  struct Edge {
    int active;      // index into contacts_
    Vec2 direction;  // force direction (unnormalised cone edge)
  };
  DenseLp BuildLp(const Eigen::VectorXd& limits, bool torque_rows, bool infinite_friction) const;
  // Min sum of torque ratios with every ratio <= max_ratio; variables [lambda, s_j].
  DenseLp BuildRefineLp(const Eigen::VectorXd& limits, double max_ratio) const;
  std::string JointName(int j) const;

  const robot::RobotModel* model_;
  std::vector<ActiveContact> contacts_;
  std::vector<Edge> edges_;
  Eigen::MatrixXd generalized_;  // num_dofs x edges: J_i^T e for each edge
  Eigen::MatrixXd half_plane_;   // num_dofs x (2 * contacts): J_i^T n, J_i^T t
  Eigen::VectorXd gravity_;      // G(q), displaced by WithComShift
  Eigen::VectorXd shift_rate_;   // dG/d(delta), see WithComShift
};

// One-shot helpers.
EquilibriumResult CheckEquilibrium(const kinematics::Kinematics& k,
                                   const std::vector<ActiveContact>& contacts,
                                   const Eigen::VectorXd& limits,
                                   const EquilibriumOptions& options = {});

// Slidable (thesis Alg. 2): can contacts[sliding] slide quasi-statically along the surface in
// world direction `direction` (projected on the tangent) while the other contacts stick, within
// the limits? Kinetic friction acts on the cone edge opposing the motion. A direction with no
// tangential component is reported as kInvalid. When only the verdict matters (Reachable), pass
// options with refine = false: it halves the cost.
EquilibriumResult CheckSlidable(const kinematics::Kinematics& k,
                                std::vector<ActiveContact> contacts, int sliding,
                                const Vec2& direction, const Eigen::VectorXd& limits,
                                const EquilibriumOptions& options = {});

}  // namespace foothold::statics

#endif  // FOOTHOLD_CORE_STATICS_EQUILIBRIUM_H_
