#include "tests/kstep/plan_checker.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"

namespace foothold::kstep::testing {
namespace {

using geometry::Vec2;

std::string Str(const Vec2& v) { return absl::StrFormat("(%.12g, %.12g)", v.x(), v.y()); }

}  // namespace

double DeviationFromReflection(const Vec2& incoming, const Vec2& normal, const Vec2& outgoing) {
  const Vec2 v = incoming.normalized();
  const Vec2 reflected = v - 2.0 * v.dot(normal) * normal;
  return std::acos(std::clamp(reflected.dot(outgoing.normalized()), -1.0, 1.0));
}

::testing::AssertionResult CheckPlan(const geometry::Surface& surface, const MapParams& params,
                                     const Vec2& start, const Vec2& direction, const Plan& plan) {
  auto fail = [&]() {
    ::testing::AssertionResult result = ::testing::AssertionFailure();
    result << "plan from " << Str(start) << " along " << Str(direction) << ": ";
    return result;
  };
  if (!plan.feasible) return fail() << "not feasible: " << plan.reason;
  const auto& pts = plan.points;
  if (pts.size() < 2) return fail() << "has " << pts.size() << " points";
  if (pts.front() != start) return fail() << "starts at " << Str(pts.front());
  if (plan.contacts != static_cast<int>(pts.size()) - 2) {
    return fail() << "reports " << plan.contacts << " contacts for " << pts.size() << " points";
  }
  double length = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) length += (pts[i] - pts[i - 1]).norm();
  if (std::abs(length - plan.length) > 1e-9 * (1.0 + length)) {
    return fail() << "reports length " << plan.length << ", segments sum to " << length;
  }

  const Goal& goal = params.goal;
  const Vec2& end = pts.back();
  if ((end - goal.center).norm() > goal.radius + 1e-9) {
    return fail() << "ends at " << Str(end) << ", outside the goal disc";
  }

  const std::optional<geometry::RayHit> hit = surface.RayCast(start, direction);
  if (plan.contacts == 0) {
    const double to_goal = (end - start).norm();
    if (hit && hit->distance < to_goal - 1e-9) {
      return fail() << "0 contacts, but the start ray hits the surface at " << hit->distance
                    << " before reaching the goal at " << to_goal;
    }
    const Vec2 along = (end - start);
    if (along.norm() > 1e-12 &&
        std::abs(along.normalized().dot(direction.normalized()) - 1.0) > 1e-12) {
      return fail() << "0 contacts, but does not fly along the start direction";
    }
  } else {
    if (!hit) return fail() << "the start ray never meets the surface";
    if ((hit->point.position - pts[1]).norm() > 1e-9) {
      return fail() << "first contact " << Str(pts[1]) << " is not the start ray's first hit "
                    << Str(hit->point.position);
    }
  }

  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    if ((pts[i + 1] - pts[i]).norm() == 0.0) {
      if (plan.contacts == 0) continue;  // starting inside the goal
      return fail() << "segment " << i << " has zero length";
    }
    if (!surface.SegmentInFreeSpace(pts[i], pts[i + 1])) {
      return fail() << "segment " << i << " " << Str(pts[i]) << " -> " << Str(pts[i + 1])
                    << " leaves free space";
    }
  }

  for (size_t i = 1; i + 1 < pts.size(); ++i) {
    const Vec2& c = pts[i];
    if (std::abs(surface.SignedDistance(c)) > 1e-9) {
      return fail() << "contact " << i << " " << Str(c) << " is not on the surface";
    }
    const geometry::SurfacePoint on = surface.ClosestPoint(c);
    const double theta =
        params.theta_max_rad ? *params.theta_max_rad : surface.theta_max_rad(on.loop);
    const double deviation = DeviationFromReflection(c - pts[i - 1], on.normal, pts[i + 1] - c);
    if (deviation > theta + kAngleRoundingEps) {
      return fail() << "bounce " << i << " at " << Str(c) << " deviates " << deviation
                    << " rad from the reflection, theta_max is " << theta;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace foothold::kstep::testing
