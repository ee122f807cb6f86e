#include "core/statics/margin.h"

#include <algorithm>
#include <cmath>

namespace foothold::statics {

std::vector<StaticsProblem> MarginEnds(const StaticsProblem& problem, double margin) {
  if (margin <= 0.0) return {problem};
  return {problem.WithComShift(margin), problem.WithComShift(-margin)};
}

const char* MarginEndName(int end, double margin) {
  if (margin <= 0.0) return "";
  return end == 0 ? "forward" : "back";
}

std::optional<double> StaticsProblem::LargestComShift(int sign, const Eigen::VectorXd& limits,
                                                      double cap, LpBackend backend) const {
  if (contacts_.empty()) return std::nullopt;
  const int nb = robot::kBaseDofs;
  const int nj = num_joints();
  const int nf = num_force_vars();
  const Eigen::VectorXd rate = static_cast<double>(sign) * shift_rate_;
  // Variables: cone-edge coefficients lambda >= 0, then the displacement delta >= 0; maximise
  // delta. The base rows balance G + delta rate exactly; each joint's torque
  // tau_j = G_j + delta rate_j - H_j lambda stays within +-L_j.
  DenseLp lp;
  lp.c = Eigen::VectorXd::Zero(nf + 1);
  lp.c[nf] = -1.0;
  lp.a_eq = Eigen::MatrixXd::Zero(nb, nf + 1);
  lp.a_eq.leftCols(nf) = generalized_.topRows(nb);
  lp.a_eq.col(nf) = -rate.head(nb);
  lp.b_eq = gravity_.head(nb);
  int rows = 1;
  for (int j = 0; j < nj; ++j) rows += std::isfinite(limits[j]) ? 2 : 0;
  lp.a_ub = Eigen::MatrixXd::Zero(rows, nf + 1);
  lp.b_ub = Eigen::VectorXd::Zero(rows);
  int r = 0;
  for (int j = 0; j < nj; ++j) {
    if (!std::isfinite(limits[j])) continue;
    const int d = nb + j;
    lp.a_ub.row(r).head(nf) = -generalized_.row(d);
    lp.a_ub(r, nf) = rate[d];
    lp.b_ub[r++] = limits[j] - gravity_[d];
    lp.a_ub.row(r).head(nf) = generalized_.row(d);
    lp.a_ub(r, nf) = -rate[d];
    lp.b_ub[r++] = limits[j] + gravity_[d];
  }
  lp.a_ub(r, nf) = 1.0;  // delta <= cap keeps the LP bounded (a wedged pose holds any shift)
  lp.b_ub[r] = cap;
  const LpSolution sol = SolveLp(lp, backend);
  if (sol.status != LpStatus::kOptimal) return std::nullopt;
  return std::clamp(-sol.objective, 0.0, cap);
}

std::optional<double> LargestMargin(const StaticsProblem& problem, const Eigen::VectorXd& limits,
                                    double cap, LpBackend backend) {
  // The displacements with an equilibrium form an interval, but not always one that holds 0:
  // a pose that cannot balance as it is may balance displaced. Only from an undisplaced
  // equilibrium does the largest displacement measure a margin.
  if (!problem.FeasibleUnderLimits(limits, backend)) return std::nullopt;
  // (Each LargestComShift re-checks the undisplaced pose; one LP more than needed, kept so
  // that the member stands alone.)
  const std::optional<double> forward = problem.LargestComShift(+1, limits, cap, backend);
  if (!forward) return std::nullopt;
  const std::optional<double> back = problem.LargestComShift(-1, limits, cap, backend);
  if (!back) return std::nullopt;
  return std::min(*forward, *back);
}

}  // namespace foothold::statics
