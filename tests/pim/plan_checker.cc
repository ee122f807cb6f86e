#include "tests/pim/plan_checker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/ik/penetration.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/named_points.h"
#include "core/statics/equilibrium.h"
#include "core/statics/surface_contacts.h"

namespace foothold::pim {
namespace {

// The most any named point moves between two poses (the checker's own Travel).
double Travel(const kinematics::NamedPoints& points, const Eigen::VectorXd& a,
              const Eigen::VectorXd& b) {
  const std::vector<Eigen::Vector2d> pa = points.Positions(a), pb = points.Positions(b);
  double most = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) most = std::max(most, (pa[i] - pb[i]).norm());
  return most;
}

void ExpectStaticEquation(const robot::RobotModel& model, const geometry::Surface& ground,
                          const Waypoint& w, const Eigen::VectorXd& limits, std::size_t i) {
  const kinematics::Kinematics k(model, w.q);
  // G(q) = tau + sum J^T f, with the plan's own numbers.
  Eigen::VectorXd residual = k.GravityVector();
  residual.tail(model.num_joints()) -= w.torque;
  ASSERT_EQ(w.contacts, ActiveContacts(w.state));
  for (std::size_t c = 0; c < w.contacts.size(); ++c) {
    residual -= k.ContactJacobian(w.contacts[c]).transpose() * w.forces[c];
    const geometry::SurfacePoint p = ground.ClosestPoint(k.ContactPosition(w.contacts[c]));
    EXPECT_LT((p.position - k.ContactPosition(w.contacts[c])).norm(), 1e-6) << "waypoint " << i;
    const double fn = w.forces[c].dot(p.normal), ft = w.forces[c].dot(p.tangent);
    EXPECT_GE(fn, -1e-6) << "waypoint " << i << ": the ground pulls";
    EXPECT_LE(std::abs(ft), ground.friction(p.loop) * fn + 1e-6)
        << "waypoint " << i << ": outside the cone";
  }
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-6) << "waypoint " << i << " is not in equilibrium";
  for (int j = 0; j < model.num_joints(); ++j) {
    EXPECT_LE(std::abs(w.torque[j]), limits[j] * (1 + 1e-9) + 1e-9)
        << "waypoint " << i << " joint " << j;
  }
  std::vector<int> touching;
  for (int c = 0; c < model.num_contacts(); ++c) {
    if (std::abs(ground.SignedDistance(k.ContactPosition(c))) <= 1e-6) touching.push_back(c);
  }
  const ik::BodyCheck body = ik::CheckBodyAgainstSurface(k, ground, touching, 1e-6);
  EXPECT_TRUE(body.ok) << "waypoint " << i << ": " << body.reason;
}

void ExpectStanding(const robot::RobotModel& model, const geometry::Surface& ground,
                    const Waypoint& last, const PlanClaims& claims) {
  const StandingGoal& s = claims.standing;
  const kinematics::Kinematics k(model, last.q);
  EXPECT_EQ(last.state, s.feet) << "the plan does not end on the feet alone";
  EXPECT_LE(std::abs(std::remainder(k.link_frame(s.upright_link).angle - s.upright_angle,
                                    2 * std::numbers::pi)),
            s.upright_tolerance + 1e-12);
  EXPECT_GE(ground.SignedDistance(k.ContactPosition(s.height_point)), s.min_height);
  double lo = INFINITY, hi = -INFINITY;
  for (int c : ActiveContacts(s.feet)) {
    lo = std::min(lo, k.ContactPosition(c).x());
    hi = std::max(hi, k.ContactPosition(c).x());
  }
  const double com = k.CenterOfMass().x();
  EXPECT_GE(com - lo, claims.margin - 1e-9)
      << "the centre of mass is not inside the feet by the margin";
  EXPECT_GE(hi - com, claims.margin - 1e-9)
      << "the centre of mass is not inside the feet by the margin";
}

}  // namespace

bool HoldsDisplaced(const robot::RobotModel& model, const geometry::Surface& ground,
                    const Waypoint& w, const Eigen::VectorXd& limits, double shift) {
  const kinematics::Kinematics k(model, w.q);
  std::vector<robot::Link> links = model.links();
  for (int i = 0; i < model.num_links(); ++i) {
    const kinematics::Frame& f = k.link_frame(i);
    links[i].com += Eigen::Vector2d(f.cos * shift, -f.sin * shift);  // world (shift, 0) in link i
  }
  absl::StatusOr<robot::RobotModel> displaced = robot::MakeRobotModel(
      model.name(), links, model.joints(), model.contacts(), model.default_friction());
  EXPECT_TRUE(displaced.ok()) << displaced.status();
  if (!displaced.ok()) return false;
  const kinematics::Kinematics kd(*displaced, w.q);
  std::vector<statics::ActiveContact> contacts = statics::ContactsOnSurface(kd, ground, w.contacts);
  for (statics::ActiveContact& c : contacts)
    c.slide = Has(w.slide.contacts, c.contact) ? w.slide.direction : 0;
  statics::EquilibriumOptions clp;
  clp.backend = statics::LpBackend::kClp;
  return statics::CheckEquilibrium(kd, contacts, limits, clp).feasible;
}

void ExpectValidPlan(const RecoveryPlan& plan, const robot::RobotModel& model,
                     const geometry::Surface& ground, const Eigen::VectorXd& start,
                     const PlanClaims& claims) {
  ASSERT_TRUE(plan.feasible) << plan.reason;
  ASSERT_GE(plan.waypoints.size(), 2u);
  const kinematics::NamedPoints points(model);
  EXPECT_EQ(plan.stability_margin, claims.margin);
  EXPECT_LE(Travel(points, plan.waypoints.front().q, start), plan.start_settle.max_move + 1e-9);
  EXPECT_LT(Travel(points, plan.waypoints.front().q, plan.start_settle.q), 1e-9);
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i) {
    const Waypoint& w = plan.waypoints[i];
    ExpectStaticEquation(model, ground, w, claims.limits, i);
    // Kept with the margin (a little less than claimed would be rounding, not a margin).
    const double m = claims.margin * (1 - 1e-6);
    EXPECT_GE(w.margin, claims.margin - 1e-9)
        << "waypoint " << i << " reports less than the margin";
    if (claims.margin > 0.0) {
      EXPECT_TRUE(HoldsDisplaced(model, ground, w, claims.limits, +m))
          << "waypoint " << i << " tips forward";
      EXPECT_TRUE(HoldsDisplaced(model, ground, w, claims.limits, -m))
          << "waypoint " << i << " tips back";
    }
    if (i == 0) continue;
    const Waypoint& prev = plan.waypoints[i - 1];
    EXPECT_TRUE(prev.state != w.state || (prev.q - w.q).norm() > 0.0)
        << "waypoint " << i << " repeats the one before";
    if (prev.state == w.state) {
      EXPECT_LE(Travel(points, prev.q, w.q), claims.resolution * (1 + 1e-9)) << "waypoint " << i;
    } else {
      EXPECT_EQ(NumActive(prev.state ^ w.state), 1) << "waypoint " << i << " changes two contacts";
      EXPECT_LT(Travel(points, prev.q, w.q), 1e-9) << "a contact changes while moving";
    }
  }
  ExpectStanding(model, ground, plan.waypoints.back(), claims);
}

}  // namespace foothold::pim
