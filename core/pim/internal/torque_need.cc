#include "core/pim/internal/torque_need.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace foothold::pim {

float RoundUp(double value) {
  if (std::isinf(value)) return std::numeric_limits<float>::infinity();
  float f = static_cast<float>(value);
  if (static_cast<double>(f) < value) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

void TorqueNeed::Absorb(const TorqueNeed& pose) {
  if (sufficient.empty()) {
    *this = pose;
    return;
  }
  ratio = std::max(ratio, pose.ratio);
  for (std::size_t j = 0; j < sufficient.size(); ++j) {
    sufficient[j] = std::max(sufficient[j], pose.sufficient[j]);
  }
  for (std::size_t i = 0; i < necessary.size(); ++i) {
    necessary[i] = std::max(necessary[i], pose.necessary[i]);
  }
}

MaskVerdict Classify(const TorqueNeed& need, const Eigen::VectorXd& limits,
                     const Eigen::VectorXd& build_limits) {
  const int n = need.num_joints();
  // Fractions of the build limits that the mask leaves to each joint.
  Eigen::VectorXd fraction(n);
  for (int j = 0; j < n; ++j) fraction[j] = limits[j] / build_limits[j];
  const double largest = fraction.maxCoeff();
  const double smallest = fraction.minCoeff();

  // Stored needs are rounded up to float: they prove feasibility as they are, and prove
  // infeasibility only when they exceed a limit by more than that rounding.
  constexpr double kRounding = 1.0 + 1e-6;
  if (need.ratio > largest * kRounding) return MaskVerdict::kInfeasible;
  if (need.ratio <= smallest) return MaskVerdict::kFeasible;  // uniform cap at `smallest`
  bool sufficient = true;
  for (int j = 0; j < n; ++j) sufficient = sufficient && need.sufficient[j] <= limits[j];
  if (sufficient) return MaskVerdict::kFeasible;

  bool decided_feasible = false;
  for (int j = 0; j < n; ++j) {
    // The largest share any other joint gets decides which caps apply to joint j.
    double others = 0.0;
    for (int k = 0; k < n; ++k) {
      if (k != j) others = std::max(others, fraction[k]);
    }
    double others_min = std::numeric_limits<double>::infinity();
    for (int k = 0; k < n; ++k) {
      if (k != j) others_min = std::min(others_min, fraction[k]);
    }
    for (int c = 0; c < kNumCaps; ++c) {
      const float needed = need.necessary[c * n + j];
      // Lower bound: every other joint is within cap c, so joint j needs at least `needed`.
      if (others <= kNeedCaps[c] && limits[j] * kRounding < needed) return MaskVerdict::kInfeasible;
      // Witness: the equilibrium behind `needed` keeps the others within cap c <= their limits.
      if (others_min >= kNeedCaps[c] && limits[j] >= needed) decided_feasible = true;
    }
  }
  return decided_feasible ? MaskVerdict::kFeasible : MaskVerdict::kCheck;
}

}  // namespace foothold::pim
