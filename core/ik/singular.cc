#include "core/ik/singular.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace foothold::ik {
namespace {

constexpr double kLimitSlack = 1e-9;

double Angle(const Vec2& v) { return std::atan2(v.y(), v.x()); }

// All subsets of `items` with 1..max_size elements, in lexicographic order.
void Subsets(const std::vector<int>& items, size_t start, int max_size, std::vector<int>& current,
             std::vector<std::vector<int>>& out) {
  for (size_t i = start; i < items.size(); ++i) {
    current.push_back(items[i]);
    out.push_back(current);
    if (static_cast<int>(current.size()) < max_size) Subsets(items, i + 1, max_size, current, out);
    current.pop_back();
  }
}

}  // namespace

std::optional<double> StraightAngle(const robot::RobotModel& model, int joint) {
  const robot::Joint& j = model.joints()[joint];
  const Vec2 parent_axis = j.origin;                      // parent origin -> this joint
  const Vec2 child_axis = model.distal_point(joint + 1);  // this joint -> child's far end
  if (parent_axis.norm() == 0.0 || child_axis.norm() == 0.0) return std::nullopt;
  // offset + direction * q = angle(parent_axis) - angle(child_axis)  (mod 2 pi)
  const double two_pi = 2.0 * std::numbers::pi;
  double q = j.direction * (Angle(parent_axis) - Angle(child_axis) - j.offset);
  q = std::remainder(q, two_pi);  // in [-pi, pi]
  // Find a representative inside the limits, if any.
  if (std::isfinite(j.lower)) {
    q += two_pi * std::ceil((j.lower - kLimitSlack - q) / two_pi);
  }
  if (q < j.lower - kLimitSlack || q > j.upper + kLimitSlack) return std::nullopt;
  return std::clamp(q, j.lower, j.upper);
}

std::vector<Eigen::VectorXd> SingularCandidates(const robot::RobotModel& model,
                                                const std::vector<PointTarget>& targets,
                                                const std::vector<Eigen::VectorXd>& seeds,
                                                const CandidateOptions& options) {
  std::vector<int> straightenable;
  std::vector<double> straight(model.num_joints(), 0.0);
  for (int j = 0; j < model.num_joints(); ++j) {
    if (auto a = StraightAngle(model, j)) {
      straightenable.push_back(j);
      straight[j] = *a;
    }
  }
  std::vector<std::vector<int>> sets;
  std::vector<int> current;
  Subsets(straightenable, 0, options.max_straight, current, sets);

  std::vector<Eigen::VectorXd> out;
  for (const Eigen::VectorXd& seed : seeds) {
    for (const std::vector<int>& set : sets) {
      if (options.stop->ShouldStop()) return out;
      Eigen::VectorXd q = seed;
      IkOptions ik = options.ik;
      for (int j : set) {
        q[robot::kBaseDofs + j] = straight[j];
        ik.locked_joints.push_back(j);
      }
      const IkResult r = SolveIk(model, targets, q, ik);
      if (!r.converged) continue;
      bool duplicate = false;
      for (const Eigen::VectorXd& c : out) {
        duplicate = duplicate || (c - r.q).lpNorm<Eigen::Infinity>() <= options.duplicate_distance;
      }
      if (!duplicate) out.push_back(r.q);
    }
  }
  return out;
}

std::vector<Eigen::VectorXd> SingularCandidatesOnSurface(const robot::RobotModel& model,
                                                         const geometry::Surface& surface,
                                                         const std::vector<SurfaceTarget>& targets,
                                                         const std::vector<Eigen::VectorXd>& seeds,
                                                         const CandidateOptions& options) {
  return SingularCandidates(model, TargetsOnSurface(surface, targets), seeds, options);
}

}  // namespace foothold::ik
