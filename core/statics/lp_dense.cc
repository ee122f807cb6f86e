// Dense two-phase tableau simplex for small LPs. Dantzig pricing, switching to Bland's rule
// after a number of pivots so degenerate problems (common in statics: many zero right-hand
// sides) cannot cycle.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/statics/lp.h"

namespace foothold::statics {
namespace {

using Tableau = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr double kPivotEps = 1e-10;
constexpr double kCostEps = 1e-10;
constexpr int kBlandAfter = 50;
constexpr int kMaxPivots = 5000;

enum class Outcome { kOptimal, kUnbounded, kStalled };

class Simplex {
 public:
  Simplex(Tableau t, std::vector<int> basis, int first_forbidden)
      : t_(std::move(t)), basis_(std::move(basis)), forbidden_(first_forbidden) {}

  Tableau& t() { return t_; }
  std::vector<int>& basis() { return basis_; }
  int rows() const { return static_cast<int>(t_.rows()) - 1; }
  int rhs() const { return static_cast<int>(t_.cols()) - 1; }

  void Pivot(int r, int c) {
    t_.row(r) /= t_(r, c);
    for (int i = 0; i <= rows(); ++i) {
      if (i != r && t_(i, c) != 0.0) t_.row(i) -= t_(i, c) * t_.row(r);
    }
    basis_[r] = c;
  }

  // Minimise over columns [0, limit) with the objective row already priced.
  Outcome Run(int limit) {
    const int m = rows();
    for (int it = 0; it < kMaxPivots; ++it) {
      const bool bland = it >= kBlandAfter;
      int enter = -1;
      double best = -kCostEps;
      for (int j = 0; j < limit; ++j) {
        const double r = t_(m, j);
        if (r < best) {
          enter = j;
          if (bland) break;
          best = r;
        }
      }
      if (enter < 0) return Outcome::kOptimal;
      int leave = -1;
      double ratio = 0.0;
      for (int i = 0; i < m; ++i) {
        const double a = t_(i, enter);
        if (a <= kPivotEps) continue;
        const double q = t_(i, rhs()) / a;
        if (leave < 0 || q < ratio - 1e-12 || (q <= ratio + 1e-12 && basis_[i] < basis_[leave])) {
          leave = i;
          ratio = q;
        }
      }
      if (leave < 0) return Outcome::kUnbounded;
      Pivot(leave, enter);
    }
    return Outcome::kStalled;
  }

  // Set the objective row to the reduced costs of `cost` (one entry per column) for the basis.
  void Price(const Eigen::VectorXd& cost) {
    const int m = rows();
    t_.row(m).setZero();
    t_.row(m).head(cost.size()) = cost.transpose();
    for (int i = 0; i < m; ++i) {
      const double cb = basis_[i] < cost.size() ? cost[basis_[i]] : 0.0;
      if (cb != 0.0) t_.row(m) -= cb * t_.row(i);
    }
  }

  int forbidden() const { return forbidden_; }

 private:
  Tableau t_;
  std::vector<int> basis_;
  int forbidden_;  // columns from here on are artificial
};

// The problem in standard form with a starting basis: each <= row with b >= 0 starts with its
// slack in the basis, every other row with an artificial (columns from `art0` on).
struct Start {
  Simplex simplex;
  int num_art = 0;
  double b_norm = 0.0;  // |b|_1: the scale phase 1's infeasibility is judged against
};

Start InitialTableau(const DenseLp& lp) {
  const int n = static_cast<int>(lp.c.size());
  const int m_eq = static_cast<int>(lp.b_eq.size());
  const int m_ub = static_cast<int>(lp.b_ub.size());
  const int m = m_eq + m_ub;
  std::vector<bool> needs_artificial(m);
  int num_art = 0;
  for (int i = 0; i < m; ++i) {
    needs_artificial[i] = i < m_eq || lp.b_ub[i - m_eq] < 0.0;
    num_art += needs_artificial[i];
  }
  const int art0 = n + m_ub;
  const int cols = art0 + num_art;
  Tableau t = Tableau::Zero(m + 1, cols + 1);
  std::vector<int> basis(m);
  int next_art = art0;
  double b_norm = 0.0;
  for (int i = 0; i < m; ++i) {
    double b;
    if (i < m_eq) {
      t.row(i).head(n) = lp.a_eq.row(i);
      b = lp.b_eq[i];
    } else {
      t.row(i).head(n) = lp.a_ub.row(i - m_eq);
      t(i, n + i - m_eq) = 1.0;
      b = lp.b_ub[i - m_eq];
    }
    t(i, cols) = b;
    b_norm += std::abs(b);
    if (b < 0.0) t.row(i) = -t.row(i);
    if (needs_artificial[i]) {
      t(i, next_art) = 1.0;
      basis[i] = next_art++;
    } else {
      basis[i] = n + i - m_eq;
    }
  }
  return Start{Simplex(std::move(t), std::move(basis), art0), num_art, b_norm};
}

enum class Phase1 { kFeasible, kInfeasible, kStalled };

// Phase 1: minimise the sum of the artificials; the problem is feasible when it reaches zero.
// Then pivot the artificials (at zero) out of the basis where a real column can replace them.
Phase1 FindFeasibleBasis(Start& start) {
  Simplex& s = start.simplex;
  const int m = s.rows(), cols = s.rhs(), art0 = s.forbidden();
  Eigen::VectorXd phase1 = Eigen::VectorXd::Zero(cols);
  phase1.tail(start.num_art).setOnes();
  s.Price(phase1);
  if (s.Run(cols) != Outcome::kOptimal) return Phase1::kStalled;  // bounded: only a stall
  const double infeasibility = -s.t()(m, cols);
  if (infeasibility > 1e-9 * (1.0 + start.b_norm)) return Phase1::kInfeasible;
  for (int i = 0; i < m; ++i) {
    if (s.basis()[i] < art0) continue;
    int best = -1;
    for (int j = 0; j < art0; ++j) {
      if (std::abs(s.t()(i, j)) > 1e-9 &&
          (best < 0 || std::abs(s.t()(i, j)) > std::abs(s.t()(i, best))))
        best = j;
    }
    if (best >= 0) s.Pivot(i, best);  // else the row is redundant
  }
  return Phase1::kFeasible;
}

// Phase 2: minimise c over the real columns from a feasible basis.
LpSolution Optimise(Simplex& s, const DenseLp& lp) {
  const int n = static_cast<int>(lp.c.size());
  const int m = s.rows(), cols = s.rhs();
  Eigen::VectorXd phase2 = Eigen::VectorXd::Zero(cols);
  phase2.head(n) = lp.c;
  s.Price(phase2);
  LpSolution out;
  const Outcome o = s.Run(s.forbidden());
  if (o == Outcome::kUnbounded) out.status = LpStatus::kUnbounded;
  if (o != Outcome::kOptimal) return out;
  out.status = LpStatus::kOptimal;
  out.x = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < m; ++i) {
    if (s.basis()[i] < n) out.x[s.basis()[i]] = std::max(0.0, s.t()(i, cols));
  }
  out.objective = lp.c.dot(out.x);
  return out;
}

}  // namespace

LpSolution SolveLpDense(const DenseLp& lp) {
  Start start = InitialTableau(lp);
  if (start.num_art > 0) {
    LpSolution out;
    switch (FindFeasibleBasis(start)) {
      case Phase1::kFeasible:
        break;
      case Phase1::kInfeasible:
        out.status = LpStatus::kInfeasible;
        return out;
      case Phase1::kStalled:
        return out;  // kFailed: SolveLp hands it to Clp
    }
  }
  return Optimise(start.simplex, lp);
}

}  // namespace foothold::statics
