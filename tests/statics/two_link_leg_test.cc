#include "core/statics/two_link_leg.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace foothold::statics::two_link {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(TwoLinkLeg, MechanicalAdvantageMatchesTheThesisForUnitLinks) {
  // Thesis 2.4.1: [F_z; F_x] = 1/sin(theta_b) [z_h -z_k; x_h -x_k] [tau_k; tau_h].
  for (double bent : {0.2, 0.7, 1.3, -0.9}) {
    const LegPose leg = MakeLegPose(1.0, 1.0, 1.2, bent);
    const auto K = MechanicalAdvantageVectors(leg);
    const double tk = 3.0, th = -2.0;
    const double s = std::sin(bent);
    const double fz = (leg.hip.y() * tk - leg.knee.y() * th) / s;
    const double fx = (leg.hip.x() * tk - leg.knee.x() * th) / s;
    const Vec2 f = K.knee * tk + K.hip * (-th);
    EXPECT_NEAR(f.x(), fx, 1e-12);
    EXPECT_NEAR(f.y(), fz, 1e-12);
    // And the torques that force needs are the ones we started from.
    const auto tau = JointTorques(leg, f);
    EXPECT_NEAR(tau[0], tk, 1e-12);
    EXPECT_NEAR(tau[1], th, 1e-12);
    // K_k along r_H, K_h along r_K, both scaled by 1/sin(theta_b).
    EXPECT_NEAR(K.knee.norm(), leg.hip.norm() / std::abs(s), 1e-12);
    EXPECT_NEAR(K.hip.norm(), leg.knee.norm() / std::abs(s), 1e-12);
  }
}

TEST(TwoLinkLeg, VerticalCollinearForceIsKneeTorqueOverKneeOffset) {
  // Thesis 2.5.3: with the hip above the contact, F_z = tau_k / x_k, for any link lengths.
  const double l1 = 0.4, l2 = 0.6;
  for (double hip_height : {0.3, 0.6, 0.95}) {
    // Knee angle from the vertical so that the hip lands on the z axis.
    const double c = (l1 * l1 + hip_height * hip_height - l2 * l2) / (2 * l1 * hip_height);
    const double shin = kPi / 2 - std::acos(c);
    const Vec2 knee = l1 * Vec2(std::cos(shin), std::sin(shin));
    const Vec2 to_hip = Vec2(0, hip_height) - knee;
    const double bent = std::atan2(knee.x() * to_hip.y() - knee.y() * to_hip.x(), knee.dot(to_hip));
    const LegPose leg = MakeLegPose(l1, l2, shin, bent);
    ASSERT_NEAR(leg.hip.x(), 0.0, 1e-12);
    const auto K = MechanicalAdvantageVectors(leg);
    EXPECT_NEAR(K.knee.y(), 1.0 / leg.knee.x(), 1e-9);
    EXPECT_NEAR(K.knee.x(), 0.0, 1e-12);
  }
}

TEST(TwoLinkLeg, ForceRegionIsTheStripIntersection) {
  const LegPose leg = MakeLegPose(0.5, 0.5, 1.9, -1.2);
  ForceLimits lim{20.0, 30.0};
  lim.unilateral_contact = false;
  // Without the contact constraint the region is the parallelogram with vertices
  // K_k (+-tau_k) - K_h (+-tau_h): every combination of limiting torques.
  const ForceRegion region = FeasibleForceRegion(leg, lim);
  ASSERT_TRUE(region.bounded);
  ASSERT_EQ(region.vertices.size(), 4u);
  const auto K = MechanicalAdvantageVectors(leg);
  for (double sk : {-1.0, 1.0}) {
    for (double sh : {-1.0, 1.0}) {
      const Vec2 v = K.knee * sk * lim.knee_torque - K.hip * sh * lim.hip_torque;
      double best = 1e9;
      for (const Vec2& w : region.vertices) best = std::min(best, (w - v).norm());
      EXPECT_LT(best, 1e-7);
    }
  }
  // Each knee-limited edge lies tau_k / |r_K| from the line through O along r_K.
  for (const Vec2& w : region.vertices) {
    const double d = std::abs(leg.knee.x() * w.y() - leg.knee.y() * w.x()) / leg.knee.norm();
    EXPECT_NEAR(d, lim.knee_torque / leg.knee.norm(), 1e-7);
  }
  // With the ground and friction: vertices are feasible, the cone trims the region.
  ForceLimits ground{20.0, 30.0, 0.5};
  const ForceRegion r2 = FeasibleForceRegion(leg, ground);
  ASSERT_TRUE(r2.bounded);
  ASSERT_GE(r2.vertices.size(), 3u);
  for (const Vec2& w : r2.vertices) {
    EXPECT_TRUE(ForceFeasible(leg, ground, w, 1e-9));
    EXPECT_GE(w.y(), -1e-9);
    EXPECT_LE(std::abs(w.x()), 0.5 * w.y() + 1e-7);
  }
  EXPECT_TRUE(ForceFeasible(leg, ground, Vec2::Zero()));
  EXPECT_FALSE(ForceFeasible(leg, ground, Vec2(0, -1)));
}

TEST(TwoLinkLeg, FixingAJointNeverShrinksTheRegion) {
  // Proposition 1: a leg with a joint structurally fixed (here: the knee carries any torque, as
  // a knee cap does) can hold every force the free leg can, and more.
  const LegPose leg = MakeLegPose(0.5, 0.5, 1.7, -0.8);
  ForceLimits free_knee{20.0, 30.0, 0.7};
  ForceLimits fixed_knee = free_knee;
  fixed_knee.knee_torque = std::numeric_limits<double>::infinity();
  const ForceRegion small = FeasibleForceRegion(leg, free_knee);
  ASSERT_TRUE(small.bounded);
  for (const Vec2& v : small.vertices) EXPECT_TRUE(ForceFeasible(leg, fixed_knee, v));
  // A force along the line from the contact to the hip needs no hip torque and only knee
  // torque: out of reach with the free knee, held with the fixed one.
  const Vec2 along_hip = 1e4 * leg.hip.normalized();
  EXPECT_FALSE(ForceFeasible(leg, free_knee, along_hip));
  EXPECT_TRUE(ForceFeasible(leg, fixed_knee, along_hip));
}

TEST(TwoLinkLeg, SingularLegHoldsForcesAlongItselfWithoutTorque) {
  // Unbent leg standing vertically: any push along the leg needs no torque (thesis 2.4.3).
  const LegPose leg = MakeLegPose(0.5, 0.5, kPi / 2, 0.0);
  ForceLimits lim{1.0, 1.0, 0.6};
  EXPECT_TRUE(ForceFeasible(leg, lim, Vec2(0, 1e5)));
  EXPECT_FALSE(FeasibleForceRegion(leg, lim).bounded);
  EXPECT_TRUE(std::isinf(MechanicalAdvantageVectors(leg).knee.norm()));
  // Bending shrinks the vertical force the same torque can make, like 1/sin(theta_b).
  const LegPose bent = MakeLegPose(0.5, 0.5, kPi / 2 - 0.3, 0.6);
  EXPECT_FALSE(ForceFeasible(bent, lim, Vec2(0, 1e5)));
}

TEST(TwoLinkLeg, MomentumBoundsAndStrokes) {
  const double m = 15.5, tk = 100, th = 100;
  EXPECT_NEAR(MomentumUpperBound(m, {tk, th}), std::sqrt(2 * m * kPi * (tk + th)), 1e-12);
  // Equal links: S_L = l (1 - sqrt((1 + cos S_theta) / 2)) and the two momentum forms agree.
  const double l = 1.0;
  for (double s : {0.1, 0.5, 1.0, 2.0, 3.0}) {
    const double sl = StrokeLength(l / 2, l / 2, s);
    EXPECT_NEAR(sl, l * (1 - std::sqrt((1 + std::cos(s)) / 2)), 1e-12);
    EXPECT_NEAR(CollinearStrokeMomentumFromLength(m, tk, l, sl), CollinearStrokeMomentum(m, tk, s),
                1e-9);
    EXPECT_LE(CollinearStrokeMomentum(m, tk, s), MomentumUpperBound(m, {tk, th}));
  }
  // Full stroke with the knee alone reaches the bound for one joint.
  EXPECT_NEAR(CollinearStrokeMomentum(m, tk, kPi), MomentumUpperBound(m, {tk}), 1e-9);
  // Thesis fig. 2-6: bending by a tenth of the leg gives more than half the full-stroke momentum.
  EXPECT_GT(CollinearStrokeMomentumFromLength(m, tk, l, 0.1 * l),
            0.5 * CollinearStrokeMomentumFromLength(m, tk, l, l));
}

TEST(TwoLinkLeg, IntegratedStrokeWorkMatchesTheClosedForm) {
  // Push a point mass at the hip up a vertical collinear stroke with the knee torque alone,
  // using the force from the mechanical-advantage vector, F_z = K_k,z tau_k. Integrating
  // F_z dz from the bent start to the straight leg must give the work tau_k S_theta, hence
  // momentum sqrt(2 m tau_k S_theta). Substituting z = l - u^2 removes the 1/x_k singularity.
  const double l = 1.0, m = 10.0, tk = 50.0, s_theta = 1.4;
  const double z0 = l * std::cos(s_theta / 2);
  const double u0 = std::sqrt(l - z0);
  const int n = 20000;
  auto integrand = [&](double u) {
    const double z = l - u * u;
    // Leg with the hip at (0, z): knee offset x_k = sqrt((l/2)^2 - (z/2)^2).
    const double xk = std::sqrt(std::max(0.0, l * l / 4 - z * z / 4));
    const double shin = std::atan2(z / 2, xk);
    const double bent = kPi - 2 * shin;  // thigh heads back to the z axis
    const LegPose leg = MakeLegPose(l / 2, l / 2, shin, bent);
    const double fz = MechanicalAdvantageVectors(leg).knee.y() * tk;
    return fz * 2 * u;  // F dz with dz = -2u du, integrating u from u0 down to 0
  };
  // Composite midpoint rule on [0, u0]: never evaluates the singular straight leg itself.
  double work = 0.0;
  const double h = u0 / n;
  for (int i = 0; i < n; ++i) work += integrand((i + 0.5) * h);
  work *= h;
  EXPECT_NEAR(work, tk * s_theta, 1e-6 * tk * s_theta);
  EXPECT_NEAR(std::sqrt(2 * m * work), CollinearStrokeMomentum(m, tk, s_theta), 1e-5);
}

}  // namespace
}  // namespace foothold::statics::two_link
