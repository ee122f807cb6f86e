#include "core/pim/internal/reachable.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "core/ik/ik.h"
#include "core/pim/internal/balance.h"

namespace foothold::pim {

Eigen::VectorXd Halfway(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd d = b - a;
  // The base pitch is an angle: turn the short way round (the IK leaves it unwrapped).
  d[2] = std::remainder(d[2], 2.0 * std::numbers::pi);
  return a + 0.5 * d;
}

bool MotionChecker::Reachable(const Placement& a, const Placement& b, const Eigen::VectorXd& qa,
                              const Eigen::VectorXd& qb, Slide slide, Motion* motion) const {
  motion->path.clear();
  motion->need = TorqueNeed();
  motion->travel = poses_->Travel(qa, qb);
  // The end poses, in motion: a sliding contact already slides there.
  for (const Eigen::VectorXd* q : {&qa, &qb}) {
    if (!Feasible(*q, a.state, slide, motion)) return false;
  }
  return Bisect(a, b, qa, qb, slide, 0, motion);
}

bool MotionChecker::Feasible(const Eigen::VectorXd& q, ContactState state, Slide slide,
                             Motion* motion) const {
  if (!params_.record_needs) return poses_->Feasible(q, state, slide);
  const PoseVerdict verdict = poses_->Check(q, state, slide);
  if (verdict.feasible) motion->need.Absorb(verdict.need);
  return verdict.feasible;
}

bool MotionChecker::Bisect(const Placement& a, const Placement& b, const Eigen::VectorXd& qa,
                           const Eigen::VectorXd& qb, Slide slide, int depth,
                           Motion* motion) const {
  const double d = poses_->Travel(qa, qb);
  if (d <= params_.resolution) return true;
  if (depth >= params_.max_depth || stop_->ShouldStop()) return false;
  const std::optional<Placement> m = Midpoint(a, b, poses_->surface());
  if (!m) return false;
  const ik::IkResult ik =
      ik::SolveIkOnSurface(poses_->model(), poses_->surface(), m->Targets(), Halfway(qa, qb));
  if (!ik.converged) return false;
  Eigen::VectorXd mid = ik.q;
  if (!poses_->Feasible(mid, a.state, slide)) {
    // The mean pose has its centre of mass off the support: a quasi-static motion would keep
    // it over the support, so move it there within the self-motion manifold and retry.
    const std::vector<ik::PointTarget> points =
        ik::TargetsOnSurface(poses_->surface(), m->Targets());
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const ik::PointTarget& p : points) {
      lo = std::min(lo, p.position.x());
      hi = std::max(hi, p.position.x());
    }
    const std::optional<std::pair<double, double>> window = BalanceWindow(lo, hi, poses_->margin());
    if (!window) return false;
    std::optional<Eigen::VectorXd> balanced =
        BalanceOver(poses_->model(), points, mid, window->first, window->second);
    if (!balanced) return false;
    mid = *std::move(balanced);
  }
  if (std::max(poses_->Travel(mid, qa), poses_->Travel(mid, qb)) > params_.contraction * d) {
    return false;
  }
  if (!Feasible(mid, a.state, slide, motion)) return false;
  if (!Bisect(a, *m, qa, mid, slide, depth + 1, motion)) return false;
  motion->path.push_back(mid);
  return Bisect(*m, b, mid, qb, slide, depth + 1, motion);
}

}  // namespace foothold::pim
