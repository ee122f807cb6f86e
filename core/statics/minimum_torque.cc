// StaticsProblem::MinimumTorque: the per-joint torque need behind torque-limit masks.
#include <cmath>
#include <limits>

#include "core/statics/equilibrium.h"

namespace foothold::statics {

double StaticsProblem::MinimumTorque(int joint, const Eigen::VectorXd& limits,
                                     LpBackend backend) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (contacts_.empty()) return kInf;
  const int nb = robot::kBaseDofs;
  const int nj = num_joints();
  const int nf = num_force_vars();
  // Variables: cone-edge coefficients lambda >= 0, then t >= 0 with |tau_joint| <= t.
  // tau_k = G_k - H_k lambda for the joint rows; the base rows must balance exactly.
  DenseLp lp;
  lp.c = Eigen::VectorXd::Zero(nf + 1);
  lp.c[nf] = 1.0;
  lp.a_eq = Eigen::MatrixXd::Zero(nb, nf + 1);
  lp.a_eq.leftCols(nf) = generalized_.topRows(nb);
  lp.b_eq = gravity_.head(nb);
  int rows = 2;
  for (int k = 0; k < nj; ++k) rows += (k != joint && std::isfinite(limits[k])) ? 2 : 0;
  lp.a_ub = Eigen::MatrixXd::Zero(rows, nf + 1);
  lp.b_ub = Eigen::VectorXd::Zero(rows);
  int r = 0;
  const auto h = [&](int k) { return generalized_.row(nb + k); };
  const auto g = [&](int k) { return gravity_[nb + k]; };
  // G_j - H_j lambda <= t  and  H_j lambda - G_j <= t.
  lp.a_ub.row(r).head(nf) = -h(joint);
  lp.a_ub(r, nf) = -1.0;
  lp.b_ub[r++] = -g(joint);
  lp.a_ub.row(r).head(nf) = h(joint);
  lp.a_ub(r, nf) = -1.0;
  lp.b_ub[r++] = g(joint);
  for (int k = 0; k < nj; ++k) {
    if (k == joint || !std::isfinite(limits[k])) continue;
    lp.a_ub.row(r).head(nf) = -h(k);
    lp.b_ub[r++] = limits[k] - g(k);
    lp.a_ub.row(r).head(nf) = h(k);
    lp.b_ub[r++] = limits[k] + g(k);
  }
  const LpSolution sol = SolveLp(lp, backend);
  return sol.status == LpStatus::kOptimal ? sol.objective : kInf;
}

}  // namespace foothold::statics
