#include "core/statics/two_link_leg.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace foothold::statics::two_link {
namespace {

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Keep the part of a convex polygon where a . p <= b (Sutherland-Hodgman, one edge).
std::vector<Vec2> Clip(const std::vector<Vec2>& poly, const Vec2& a, double b) {
  std::vector<Vec2> out;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % n];
    const double dp = a.dot(p) - b, dq = a.dot(q) - b;
    if (dp <= 0.0) out.push_back(p);
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) {
      out.push_back(p + (q - p) * (dp / (dp - dq)));
    }
  }
  return out;
}

struct HalfPlane {
  Vec2 a;
  double b;
};

std::vector<HalfPlane> Constraints(const LegPose& leg, const ForceLimits& l) {
  // r x F = (-r_z, r_x) . F
  const Vec2 k(-leg.knee.y(), leg.knee.x()), h(-leg.hip.y(), leg.hip.x());
  std::vector<HalfPlane> c = {
      {k, l.knee_torque}, {-k, l.knee_torque}, {h, l.hip_torque}, {-h, l.hip_torque}};
  if (l.unilateral_contact) {
    const Vec2 n = l.normal.normalized();
    const Vec2 t(n.y(), -n.x());
    c.push_back({-n, 0.0});
    if (std::isfinite(l.friction)) {
      c.push_back({t - l.friction * n, 0.0});
      c.push_back({-t - l.friction * n, 0.0});
    }
  }
  return c;
}

}  // namespace

LegPose MakeLegPose(double l1, double l2, double shin_angle, double bent_angle) {
  LegPose leg;
  leg.l1 = l1;
  leg.l2 = l2;
  leg.bent_angle = bent_angle;
  leg.knee = l1 * Vec2(std::cos(shin_angle), std::sin(shin_angle));
  const double thigh = shin_angle + bent_angle;
  leg.hip = leg.knee + l2 * Vec2(std::cos(thigh), std::sin(thigh));
  return leg;
}

Eigen::Vector2d JointTorques(const LegPose& leg, const Vec2& force) {
  return Eigen::Vector2d(Cross(leg.knee, force), Cross(leg.hip, force));
}

MechanicalAdvantage MechanicalAdvantageVectors(const LegPose& leg) {
  // r_K x r_H = l1 l2 sin(theta_b): the determinant of the torque-force map.
  const double scale = 1.0 / (leg.l1 * leg.l2 * std::sin(leg.bent_angle));
  return {scale * leg.hip, scale * leg.knee};
}

bool ForceFeasible(const LegPose& leg, const ForceLimits& limits, const Vec2& force,
                   double tolerance) {
  for (const HalfPlane& h : Constraints(leg, limits)) {
    if (h.a.dot(force) > h.b + tolerance * std::max(1.0, h.a.norm() * force.norm())) return false;
  }
  return true;
}

ForceRegion FeasibleForceRegion(const LegPose& leg, const ForceLimits& limits, double clip) {
  std::vector<Vec2> poly = {Vec2(-clip, -clip), Vec2(clip, -clip), Vec2(clip, clip),
                            Vec2(-clip, clip)};
  for (const HalfPlane& h : Constraints(leg, limits)) {
    if (poly.empty()) break;
    poly = Clip(poly, h.a, h.b);
  }
  ForceRegion region;
  // Drop repeated vertices (clipping through a vertex duplicates it).
  for (const Vec2& v : poly) {
    if (region.vertices.empty() || (v - region.vertices.back()).norm() > 1e-12 * clip) {
      region.vertices.push_back(v);
    }
  }
  if (region.vertices.size() > 1 &&
      (region.vertices.front() - region.vertices.back()).norm() <= 1e-12 * clip) {
    region.vertices.pop_back();
  }
  for (const Vec2& v : region.vertices) {
    if (std::abs(v.x()) >= clip * (1 - 1e-12) || std::abs(v.y()) >= clip * (1 - 1e-12)) {
      region.bounded = false;
    }
  }
  return region;
}

double MomentumUpperBound(double mass, const std::vector<double>& torque_limits) {
  double sum = 0.0;
  for (double t : torque_limits) sum += t;
  return std::sqrt(2.0 * mass * std::numbers::pi * sum);
}

double StrokeLength(double l1, double l2, double stroke_angle) {
  return l1 + l2 - std::sqrt(l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * std::cos(stroke_angle));
}

double CollinearStrokeMomentum(double mass, double knee_torque, double stroke_angle) {
  return std::sqrt(2.0 * mass * knee_torque * stroke_angle);
}

double CollinearStrokeMomentumFromLength(double mass, double knee_torque, double leg_length,
                                         double stroke_length) {
  const double u = 1.0 - stroke_length / leg_length;
  const double c = std::clamp(2.0 * u * u - 1.0, -1.0, 1.0);
  return std::sqrt(2.0 * mass * knee_torque * std::acos(c));
}

}  // namespace foothold::statics::two_link
