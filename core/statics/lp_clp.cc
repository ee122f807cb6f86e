#include "core/statics/lp.h"

#include <ClpSimplex.hpp>
#include <limits>
#include <vector>

namespace foothold::statics {

LpSolution SolveLpClp(const DenseLp& lp) {
  const int n = static_cast<int>(lp.c.size());
  const int m_eq = static_cast<int>(lp.b_eq.size());
  const int m_ub = static_cast<int>(lp.b_ub.size());
  const int m = m_eq + m_ub;
  // Column-major sparse copy of [A_eq; A_ub].
  std::vector<CoinBigIndex> start(n + 1, 0);
  std::vector<int> index;
  std::vector<double> value;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m_eq; ++i) {
      if (lp.a_eq(i, j) != 0.0) {
        index.push_back(i);
        value.push_back(lp.a_eq(i, j));
      }
    }
    for (int i = 0; i < m_ub; ++i) {
      if (lp.a_ub(i, j) != 0.0) {
        index.push_back(m_eq + i);
        value.push_back(lp.a_ub(i, j));
      }
    }
    start[j + 1] = static_cast<CoinBigIndex>(index.size());
  }
  std::vector<double> col_lb(n, 0.0), col_ub(n, COIN_DBL_MAX), row_lb(m), row_ub(m);
  for (int i = 0; i < m_eq; ++i) row_lb[i] = row_ub[i] = lp.b_eq[i];
  for (int i = 0; i < m_ub; ++i) {
    row_lb[m_eq + i] = -COIN_DBL_MAX;
    row_ub[m_eq + i] = lp.b_ub[i];
  }
  ClpSimplex model;
  model.setLogLevel(0);
  model.loadProblem(n, m, start.data(), index.data(), value.data(), col_lb.data(), col_ub.data(),
                    lp.c.data(), row_lb.data(), row_ub.data());
  model.dual();
  LpSolution s;
  if (model.isProvenOptimal()) {
    s.status = LpStatus::kOptimal;
    s.x = Eigen::Map<const Eigen::VectorXd>(model.primalColumnSolution(), n);
    s.objective = model.objectiveValue();
  } else if (model.isProvenPrimalInfeasible()) {
    s.status = LpStatus::kInfeasible;
  } else if (model.isProvenDualInfeasible()) {
    s.status = LpStatus::kUnbounded;
  }
  return s;
}

}  // namespace foothold::statics
