// A small dense linear program and two solvers for it: COIN-OR Clp (the maintained reference)
// and a dense two-phase simplex written for the tiny problems of statics (a few dozen
// variables), which avoids Clp's per-call set-up cost. Tests cross-check the two.
//
//   minimise c^T x  subject to  A_eq x = b_eq,  A_ub x <= b_ub,  x >= 0.
#ifndef FOOTHOLD_CORE_STATICS_LP_H_
#define FOOTHOLD_CORE_STATICS_LP_H_

#include <Eigen/Core>

namespace foothold::statics {

struct DenseLp {
  Eigen::VectorXd c;
  Eigen::MatrixXd a_eq;  // rows x c.size()
  Eigen::VectorXd b_eq;
  Eigen::MatrixXd a_ub;
  Eigen::VectorXd b_ub;
};

enum class LpStatus { kOptimal, kInfeasible, kUnbounded, kFailed };

struct LpSolution {
  LpStatus status = LpStatus::kFailed;
  Eigen::VectorXd x;
  double objective = 0.0;
};

enum class LpBackend { kDenseSimplex, kClp };

LpSolution SolveLpClp(const DenseLp& lp);
LpSolution SolveLpDense(const DenseLp& lp);
// The dense solver hands a problem it cannot finish (a pivot-count stall, never seen in the
// cross-check) to Clp rather than guess.
inline LpSolution SolveLp(const DenseLp& lp, LpBackend backend) {
  if (backend == LpBackend::kClp) return SolveLpClp(lp);
  LpSolution s = SolveLpDense(lp);
  return s.status == LpStatus::kFailed ? SolveLpClp(lp) : s;
}

}  // namespace foothold::statics

#endif  // FOOTHOLD_CORE_STATICS_LP_H_
