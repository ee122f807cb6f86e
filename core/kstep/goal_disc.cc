#include "core/kstep/goal_disc.h"

#include <cmath>

#include "absl/strings/str_format.h"

namespace foothold::kstep {

absl::Status ValidateGoal(const geometry::Surface& surface, const Goal& goal) {
  if (!std::isfinite(goal.center.x()) || !std::isfinite(goal.center.y())) {
    return absl::InvalidArgumentError(absl::StrFormat("goal.center must be finite, got (%g, %g)",
                                                      goal.center.x(), goal.center.y()));
  }
  if (!std::isfinite(goal.radius) || goal.radius <= 0.0) {
    return absl::InvalidArgumentError(
        absl::StrFormat("goal.radius must be positive and finite, got %g", goal.radius));
  }
  const double clearance = surface.SignedDistance(goal.center);
  if (!(clearance > goal.radius)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "goal disc (centre (%g, %g), radius %g) must lie in free space: its centre is %g from "
        "the surface%s",
        goal.center.x(), goal.center.y(), goal.radius, std::abs(clearance),
        clearance <= 0.0 ? " on the obstacle side" : ""));
  }
  return absl::OkStatus();
}

std::optional<double> RayEntryDistance(const geometry::Vec2& origin,
                                       const geometry::Vec2& direction, const Goal& goal) {
  // |origin + t d - c|^2 = r^2 with |d| = 1: t^2 + 2 b t + q = 0.
  const geometry::Vec2 offset = origin - goal.center;
  const double q = offset.squaredNorm() - goal.radius * goal.radius;
  if (q <= 0.0) return 0.0;
  const double b = offset.dot(direction);
  if (b >= 0.0) return std::nullopt;  // outside and moving away
  const double discriminant = b * b - q;
  if (discriminant < 0.0) return std::nullopt;
  // Smaller root, written to avoid cancellation: t = q / (-b + sqrt(disc)).
  return q / (-b + std::sqrt(discriminant));
}

std::optional<double> SegmentEntryDistance(const geometry::Vec2& a, const geometry::Vec2& b,
                                           const Goal& goal) {
  const geometry::Vec2 along = b - a;
  const double length = along.norm();
  if (length == 0.0) {
    if ((a - goal.center).squaredNorm() <= goal.radius * goal.radius) return 0.0;
    return std::nullopt;
  }
  const std::optional<double> t = RayEntryDistance(a, along / length, goal);
  if (!t || *t > length) return std::nullopt;
  return t;
}

}  // namespace foothold::kstep
