#include "core/ik/ik.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"
#include "core/kinematics/kinematics.h"

namespace foothold::ik {
namespace {

constexpr double kMinDamping = 1e-6;
constexpr double kMaxDamping = 1e3;

// Longest possible distance between two contact points: the straight pieces between them along
// the chain (contact to joint, joint to joint, joint to contact), all lined up.
double ChainLength(const robot::RobotModel& m, const robot::ContactPoint& a,
                   const robot::ContactPoint& b) {
  const robot::ContactPoint& lo = a.link <= b.link ? a : b;
  const robot::ContactPoint& hi = a.link <= b.link ? b : a;
  if (lo.link == hi.link) return (lo.local - hi.local).norm();
  double length = (m.joints()[lo.link].origin - lo.local).norm();
  for (int l = lo.link + 1; l < hi.link; ++l) length += m.joints()[l].origin.norm();
  return length + hi.local.norm();
}

double WorstError(const Eigen::VectorXd& e) {
  double worst = 0.0;
  for (int i = 0; i + 1 < e.size(); i += 2) worst = std::max(worst, e.segment<2>(i).norm());
  return worst;
}

void Clamp(const robot::RobotModel& m, Eigen::VectorXd& q) {
  for (int j = 0; j < m.num_joints(); ++j) {
    const robot::Joint& joint = m.joints()[j];
    q[robot::kBaseDofs + j] = std::clamp(q[robot::kBaseDofs + j], joint.lower, joint.upper);
  }
}

class Residual {
 public:
  Residual(const robot::RobotModel& m, const std::vector<PointTarget>& t, const Eigen::VectorXd& q)
      : model_(m), targets_(t), k_(m, q), e_(2 * t.size()) {}
  void Evaluate(const Eigen::VectorXd& q) {
    k_.Update(q);
    for (size_t i = 0; i < targets_.size(); ++i) {
      e_.segment<2>(2 * i) = targets_[i].position - k_.ContactPosition(targets_[i].contact);
    }
  }
  void Jacobian(Eigen::MatrixXd& J) const {
    for (size_t i = 0; i < targets_.size(); ++i) {
      const robot::ContactPoint& c = model_.contacts()[targets_[i].contact];
      k_.PointJacobian(c.link, c.local, J.middleRows<2>(2 * i));
    }
  }
  const Eigen::VectorXd& e() const { return e_; }

 private:
  const robot::RobotModel& model_;
  const std::vector<PointTarget>& targets_;
  kinematics::Kinematics k_;
  Eigen::VectorXd e_;
};

}  // namespace

std::string CheckReach(const robot::RobotModel& model, const std::vector<PointTarget>& targets,
                       double tolerance) {
  for (size_t i = 0; i < targets.size(); ++i) {
    for (size_t j = i + 1; j < targets.size(); ++j) {
      const robot::ContactPoint& a = model.contacts()[targets[i].contact];
      const robot::ContactPoint& b = model.contacts()[targets[j].contact];
      const double want = (targets[i].position - targets[j].position).norm();
      const double reach = ChainLength(model, a, b);
      // Each contact may miss its target by `tolerance`, so a rigid pair by twice that.
      if (a.link == b.link && std::abs(want - reach) > 2 * tolerance) {
        return absl::StrFormat(
            "%s and %s are %.4f m apart on one link; their targets are %.4f m apart", a.name,
            b.name, reach, want);
      }
      if (want > reach + 2 * tolerance) {
        return absl::StrFormat(
            "targets of %s and %s are %.4f m apart; the chain between them reaches %.4f m", a.name,
            b.name, want, reach);
      }
    }
  }
  return "";
}

namespace {

// The damped least-squares step dq for residual e with Jacobian J (modified: columns of
// joints it would push past a limit are zeroed). Two passes: the second drops joints that sit
// on a limit and would be pushed past it. A and dq are the caller's workspace.
void DampedStep(const Eigen::VectorXd& q, const Eigen::VectorXd& e, const Eigen::VectorXd& lower,
                const Eigen::VectorXd& upper, double lambda, Eigen::MatrixXd& J, Eigen::MatrixXd& A,
                Eigen::VectorXd& dq) {
  const int n = static_cast<int>(q.size());
  for (int pass = 0; pass < 2; ++pass) {
    A.noalias() = J * J.transpose();
    A.diagonal().array() += lambda * lambda;
    dq.noalias() = J.transpose() * A.ldlt().solve(e);
    bool blocked = false;
    for (int i = robot::kBaseDofs; i < n; ++i) {
      const bool out_low = q[i] <= lower[i] && dq[i] < 0.0;
      const bool out_high = q[i] >= upper[i] && dq[i] > 0.0;
      if ((out_low || out_high) && J.col(i).squaredNorm() > 0.0) {
        J.col(i).setZero();
        blocked = true;
      }
    }
    if (!blocked) return;
  }
}

}  // namespace

IkResult SolveIk(const robot::RobotModel& model, const std::vector<PointTarget>& targets,
                 const Eigen::VectorXd& seed, const IkOptions& options) {
  IkResult out;
  out.q = seed;
  Clamp(model, out.q);
  if (std::string why = CheckReach(model, targets, options.tolerance); !why.empty()) {
    out.reason = "unreachable: " + why;
    return out;
  }
  const int n = model.num_dofs();
  const int m = 2 * static_cast<int>(targets.size());
  std::vector<bool> locked(n, false);
  for (int j : options.locked_joints) locked[robot::kBaseDofs + j] = true;
  const Eigen::VectorXd lower = model.lower_bounds(), upper = model.upper_bounds();

  Residual r(model, targets, out.q);
  r.Evaluate(out.q);
  out.error = WorstError(r.e());
  double cost = r.e().squaredNorm();
  double lambda = options.initial_damping;
  Eigen::MatrixXd J(m, n), J_here(m, n);
  Eigen::MatrixXd A(m, m);
  Eigen::VectorXd e = r.e(), dq(n), candidate(n);
  bool moved = true;  // the Jacobian is recomputed only after an accepted step
  for (out.iterations = 0; out.iterations < options.max_iterations; ++out.iterations) {
    if (out.error <= options.tolerance) {
      out.converged = true;
      return out;
    }
    if (moved) {
      r.Jacobian(J_here);
      for (int i = 0; i < n; ++i) {
        if (locked[i]) J_here.col(i).setZero();
      }
      moved = false;
    }
    J = J_here;
    DampedStep(out.q, e, lower, upper, lambda, J, A, dq);
    const double norm = dq.norm();
    if (norm > options.max_step) dq *= options.max_step / norm;
    candidate = out.q + dq;
    Clamp(model, candidate);
    r.Evaluate(candidate);
    const double next = r.e().squaredNorm();
    if (next < cost) {
      out.q = candidate;
      cost = next;
      e = r.e();
      out.error = WorstError(e);
      lambda = std::max(kMinDamping, lambda * 0.5);
      moved = true;
    } else {
      lambda *= 4.0;
      if (lambda > kMaxDamping) {
        out.reason = absl::StrFormat(
            "stalled %.3g m from the targets (joint limits or a local "
            "minimum)",
            out.error);
        return out;
      }
    }
  }
  if (out.error <= options.tolerance) {
    out.converged = true;
    return out;
  }
  out.reason = absl::StrFormat("no convergence in %d iterations: %.3g m from the targets",
                               options.max_iterations, out.error);
  return out;
}

std::vector<PointTarget> TargetsOnSurface(const geometry::Surface& surface,
                                          const std::vector<SurfaceTarget>& targets) {
  std::vector<PointTarget> out;
  out.reserve(targets.size());
  for (const SurfaceTarget& t : targets) out.push_back({t.contact, surface.PointAt(t.s).position});
  return out;
}

IkResult SolveIkOnSurface(const robot::RobotModel& model, const geometry::Surface& surface,
                          const std::vector<SurfaceTarget>& targets, const Eigen::VectorXd& seed,
                          const IkOptions& options) {
  return SolveIk(model, TargetsOnSurface(surface, targets), seed, options);
}

Eigen::VectorXd AnchorSeed(const robot::RobotModel& model, const Eigen::VectorXd& q, int contact,
                           const Vec2& position) {
  const kinematics::Kinematics k(model, q);
  Eigen::VectorXd out = q;
  out.head<2>() += position - k.ContactPosition(contact);
  return out;
}

}  // namespace foothold::ik
