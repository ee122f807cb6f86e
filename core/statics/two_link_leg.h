// Thesis chapter 2 as code: the massless planar two-link leg (or arm) in point contact.
//
// The contact is at the origin O, the knee at r_K, the hip at r_H; vectors are (x, z); gravity
// is neglected as in the thesis. The joint torque balancing a reaction force F on the leg is
// tau_J = r_J x F = x_J F_z - z_J F_x (thesis 2.4.1). The bent angle theta_b is the signed
// angle from the shin (O->K) to the thigh (K->H); theta_b = 0 is the singular, unbent leg.
#ifndef FOOTHOLD_CORE_STATICS_TWO_LINK_LEG_H_
#define FOOTHOLD_CORE_STATICS_TWO_LINK_LEG_H_

#include <Eigen/Core>
#include <limits>
#include <vector>

namespace foothold::statics::two_link {

using Vec2 = Eigen::Vector2d;

struct LegPose {
  double l1 = 0.5;          // shin, O to K
  double l2 = 0.5;          // thigh, K to H
  double bent_angle = 0.0;  // theta_b
  Vec2 knee = Vec2::Zero();
  Vec2 hip = Vec2::Zero();
};

// Shin leaving O at `shin_angle` (from +x, counter-clockwise), thigh turned by `bent_angle`.
LegPose MakeLegPose(double l1, double l2, double shin_angle, double bent_angle);

// (tau_k, tau_h) balancing reaction force F.
Eigen::Vector2d JointTorques(const LegPose& leg, const Vec2& force);

// Mechanical-advantage vectors (thesis 2.4.1): F = K_k tau_k + K_h (-tau_h), with
//   K_k = r_H / (l1 l2 sin theta_b),  K_h = r_K / (l1 l2 sin theta_b).
// The thesis writes the common factor as 1 / sin theta_b, for unit links. Both are infinite at
// the singular pose (sin theta_b = 0), where the leg resists forces along itself with no torque.
struct MechanicalAdvantage {
  Vec2 knee;  // K_k
  Vec2 hip;   // K_h
};
MechanicalAdvantage MechanicalAdvantageVectors(const LegPose& leg);

// The reaction forces the leg can hold (thesis 2.4.2): |r_K x F| <= tau_k_max, |r_H x F| <=
// tau_h_max (two strips parallel to r_K and r_H, half-widths tau/|r|), and, if
// `unilateral_contact`, inside the friction cone |F.t| <= mu F.n about `normal`.
struct ForceLimits {
  double knee_torque = 0.0;
  double hip_torque = 0.0;
  double friction = std::numeric_limits<double>::infinity();
  Vec2 normal = Vec2::UnitY();
  bool unilateral_contact = true;
};
bool ForceFeasible(const LegPose& leg, const ForceLimits& limits, const Vec2& force,
                   double tolerance = 1e-9);

// The region as a convex polygon (counter-clockwise). Unbounded regions (singular legs) are cut
// by a square of half-size `clip` and reported with bounded = false.
struct ForceRegion {
  std::vector<Vec2> vertices;
  bool bounded = true;
};
ForceRegion FeasibleForceRegion(const LegPose& leg, const ForceLimits& limits, double clip = 1e6);

// Momentum bounds of a stroke from rest (thesis 2.5).
// |delta m v_c| <= sqrt(2 m pi sum tau_max): each joint does at most pi * tau_max of work.
double MomentumUpperBound(double mass, const std::vector<double>& torque_limits);
// S_L = l1 + l2 - sqrt(l1^2 + l2^2 + 2 l1 l2 cos S_theta).
double StrokeLength(double l1, double l2, double stroke_angle);
// Collinear stroke driven by the knee alone at tau_k: sqrt(2 m tau_k S_theta) ...
double CollinearStrokeMomentum(double mass, double knee_torque, double stroke_angle);
// ... and, for equal links of total length l, in terms of the stroke length:
// sqrt(2 m tau_k acos(2 (1 - S_L / l)^2 - 1)).
double CollinearStrokeMomentumFromLength(double mass, double knee_torque, double leg_length,
                                         double stroke_length);

}  // namespace foothold::statics::two_link

#endif  // FOOTHOLD_CORE_STATICS_TWO_LINK_LEG_H_
