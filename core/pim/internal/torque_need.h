// What a pose, or a motion through several poses, needs from each joint — recorded once when
// the map is built so that a query with lower torque limits masks the map instead of
// rebuilding it (thesis 4.4 and 6.1).
//
// A pose is in equilibrium under limits L iff the polytope of its equilibrium torques meets the
// box |tau| <= L. Storing that polytope is too much; we store three summaries of it, relative to
// the build limits B:
//   ratio       r* = min over equilibria of max_j |tau_j| / B_j. A uniform mask L = a B is
//               feasible iff r* <= a (exact).
//   sufficient  |tau| of one equilibrium (the min-max one). L >= sufficient is feasible.
//   necessary   for each cap c in kNeedCaps and joint j, the least |tau_j| over equilibria whose
//               other joints stay within c B. With L_k = c B_k for k != j this is exact: the
//               mask "every joint at c, joint j at x" is feasible iff necessary <= x — which is
//               the motor-failure replan. For any other mask it is a sound lower bound.
// For a motion, each summary is the maximum over its poses, which keeps every statement above
// true for "all poses feasible". Masks the summaries cannot decide are classified kCheck, and
// the query re-solves the statics of those poses exactly.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_TORQUE_NEED_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_TORQUE_NEED_H_

#include <Eigen/Core>
#include <array>
#include <vector>

namespace foothold::pim {

// Fractions of the build limits at which `necessary` is recorded.
inline constexpr std::array<double, 5> kNeedCaps = {1.0, 0.5, 0.25, 0.2, 0.1};
inline constexpr int kNumCaps = static_cast<int>(kNeedCaps.size());

struct TorqueNeed {
  float ratio = 0.0f;
  std::vector<float> sufficient;  // per joint
  std::vector<float> necessary;   // [cap * num_joints + joint]

  int num_joints() const { return static_cast<int>(sufficient.size()); }
  // Fold another pose into a motion's need (componentwise maximum).
  void Absorb(const TorqueNeed& pose);
};

enum class MaskVerdict { kFeasible, kInfeasible, kCheck };

// Decide a pose or motion under per-joint limits (0 <= limits <= build_limits).
MaskVerdict Classify(const TorqueNeed& need, const Eigen::VectorXd& limits,
                     const Eigen::VectorXd& build_limits);

// Round a double need up to the next float, so a stored need is never below the true one.
float RoundUp(double value);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_TORQUE_NEED_H_
