#include "core/statics/equilibrium.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/geometry/surface_json.h"
#include "core/robot/skeleton5.h"
#include "core/robot/urdf_import.h"
#include "core/statics/surface_contacts.h"

namespace foothold::statics {
namespace {

namespace s5 = robot::skeleton5;
using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;
constexpr double g = robot::kGravity;

class Skeleton5Statics : public ::testing::Test {
 protected:
  void SetUp() override {
    auto m = s5::Load(FOOTHOLD_DEPLOY_DIR);
    ASSERT_TRUE(m.ok()) << m.status();
    model_ = *m;
  }
  Eigen::VectorXd Q(double x, double z, double pitch, double knee, double hip, double shoulder,
                    double elbow) {
    Eigen::VectorXd q(7);
    q << x, z, pitch, knee, hip, shoulder, elbow;
    return q;
  }
  std::vector<ActiveContact> Contacts(std::vector<int> ids, Vec2 normal = Vec2::UnitY(),
                                      double mu = 0.6) {
    std::vector<ActiveContact> out;
    for (int id : ids) out.push_back({id, normal, mu, 0});
    return out;
  }
  robot::RobotModel model_;
};

TEST_F(Skeleton5Statics, LyingFlatIsFeasibleWithZeroTorque) {
  kinematics::Kinematics k(model_, Q(0, 0, kPi / 2, 0, 0, kPi, 0));
  for (LpBackend b : {LpBackend::kDenseSimplex, LpBackend::kClp}) {
    const auto r =
        CheckEquilibrium(k,
                         Contacts({s5::kHeel, s5::kKneeContact, s5::kHipContact,
                                   s5::kShoulderContact, s5::kElbowContact, s5::kHandContact}),
                         model_.torque_limits(), {b});
    ASSERT_TRUE(r.feasible) << r.reason;
    EXPECT_EQ(r.verdict, Verdict::kFeasible);
    EXPECT_NEAR(r.max_torque_ratio, 0.0, 1e-9);
    EXPECT_NEAR(r.torque.norm(), 0.0, 1e-7);
    Vec2 sum = Vec2::Zero();
    for (const Vec2& f : r.forces) sum += f;
    EXPECT_NEAR(sum.x(), 0.0, 1e-7);
    EXPECT_NEAR(sum.y(), model_.total_mass() * g, 1e-7);
  }
}

TEST_F(Skeleton5Statics, HorizontalArmHeldOutNeedsItsMomentAtTheShoulder) {
  // Standing on heel and toe, upright, arm straight forward.
  kinematics::Kinematics k(model_, Q(0, 0, 0, 0, 0, kPi / 2, 0));
  const auto r = CheckEquilibrium(k, Contacts({s5::kHeel, s5::kToe}), model_.torque_limits());
  ASSERT_TRUE(r.feasible) << r.reason;
  const double arm = g * (s5::kUpperArmMass * s5::kUpperArm / 2 +
                          s5::kForearmMass * (s5::kUpperArm + s5::kForearm / 2));
  EXPECT_NEAR(r.torque[s5::kShoulder], arm, 1e-9);
  EXPECT_NEAR(r.torque[s5::kElbow], g * s5::kForearmMass * s5::kForearm / 2, 1e-9);
  // The arm is the only weight off the vertical line, so knee and hip carry the same moment.
  EXPECT_NEAR(r.torque[s5::kKnee], arm, 1e-9);
  EXPECT_NEAR(r.torque[s5::kHip], arm, 1e-9);
  EXPECT_NEAR(r.max_torque_ratio, arm / 100.0, 1e-9);
}

TEST(UniformArm, HorizontalArmNeedsMglOverTwo) {
  // A heavy base resting on two feet and one uniform arm of mass m, length l, held horizontal.
  const double m = 3.0, l = 0.8;
  const std::string urdf = R"(<robot name="arm">
    <link name="base"><inertial><origin xyz="0 0 0.5"/><mass value="20"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0"/></inertial></link>
    <link name="arm"><inertial><origin xyz="0.4 0 0"/><mass value="3"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.16" iyz="0" izz="0"/></inertial></link>
    <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/>
      <origin xyz="0 0 1"/><axis xyz="0 -1 0"/>
      <limit lower="-3" upper="3" effort="50" velocity="1"/></joint></robot>)";
  auto model = robot::ParseRobot(urdf, R"({"contacts": [
      {"name": "back", "link": "base", "position": [-0.2, 0]},
      {"name": "front", "link": "base", "position": [0.2, 0]}]})");
  ASSERT_TRUE(model.ok()) << model.status();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
  kinematics::Kinematics k(*model, q);
  const auto r = CheckEquilibrium(k, {{0, Vec2::UnitY(), 0.5, 0}, {1, Vec2::UnitY(), 0.5, 0}},
                                  model->torque_limits());
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_NEAR(r.torque[0], m * g * l / 2, 1e-9);
  // With a limit just below m g l / 2 the arm cannot be held, and the shoulder is named.
  Eigen::VectorXd weak(1);
  weak << m * g * l / 2 * 0.99;
  const auto w =
      CheckEquilibrium(k, {{0, Vec2::UnitY(), 0.5, 0}, {1, Vec2::UnitY(), 0.5, 0}}, weak);
  EXPECT_FALSE(w.feasible);
  EXPECT_EQ(w.verdict, Verdict::kTorque);
  EXPECT_THAT(w.reason, HasSubstr("torque limit of shoulder exceeded"));
}

TEST_F(Skeleton5Statics, LeaningOutsideTheFootIsInfeasibleWithReason) {
  // Sole flat on the ground, torso pitched far forward: the centre of mass is past the toe.
  kinematics::Kinematics k(model_, Q(0, 0, 0, 0, -1.5, 0, 0));
  ASSERT_GT(k.CenterOfMass().x(), s5::kSole);
  const auto r = CheckEquilibrium(k, Contacts({s5::kHeel, s5::kToe}), model_.torque_limits());
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.verdict, Verdict::kSupport);
  EXPECT_THAT(r.reason, HasSubstr("centre of mass outside support"));
  EXPECT_TRUE(std::isinf(r.max_torque_ratio));
  const auto none = CheckEquilibrium(k, {}, model_.torque_limits());
  EXPECT_EQ(none.verdict, Verdict::kNoContacts);
}

TEST_F(Skeleton5Statics, TorqueMaskNamesTheWeakJoint) {
  kinematics::Kinematics k(model_, Q(0, 0, 0, 0, 0, kPi / 2, 0));
  StaticsProblem p(k, Contacts({s5::kHeel, s5::kToe}));
  Eigen::VectorXd limits = model_.torque_limits();
  limits[s5::kShoulder] = 2.0;
  const auto r = p.Solve(limits);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.limiting_joint, s5::kShoulder);
  EXPECT_THAT(r.reason, HasSubstr("torque limit of shoulder exceeded"));
  EXPECT_FALSE(p.FeasibleUnderLimits(limits));
  // Limits at the reported required torque are feasible; a broken (zero) elbow is not.
  const auto full = p.Solve(model_.torque_limits());
  EXPECT_TRUE(p.FeasibleUnderLimits(full.required_torque.array() + 1e-9));
  Eigen::VectorXd broken = model_.torque_limits();
  broken[s5::kElbow] = 0.0;
  const auto b = p.Solve(broken);
  EXPECT_FALSE(b.feasible);
  EXPECT_EQ(b.verdict, Verdict::kTorque);
  EXPECT_THAT(b.reason, HasSubstr("elbow"));
  // ...but with the arm hanging straight the elbow needs nothing.
  kinematics::Kinematics hang(model_, Q(0, 0, 0, 0, 0, 0, 0));
  StaticsProblem ph(hang, Contacts({s5::kHeel, s5::kToe}));
  EXPECT_TRUE(ph.FeasibleUnderLimits(broken));
}

TEST_F(Skeleton5Statics, FrictionConeEdgeOnASlope) {
  // Lying on the back along a slope of angle a: feasible iff tan a <= mu.
  const double mu = 0.6;
  const std::vector<int> ids = {s5::kHeel,         s5::kKneeContact,
                                s5::kHipContact,   s5::kShoulderContact,
                                s5::kElbowContact, s5::kHandContact};
  // Exactly on the edge the forces lie on the cone edges; the dense solver accepts it, Clp's
  // tolerances may go either way there, so Clp is checked just inside and just outside.
  for (double delta : {-1e-6, 0.0, 1e-6}) {
    const double a = std::atan(mu) + delta;
    kinematics::Kinematics k(model_, Q(0, 0, kPi / 2 + a, 0, 0, kPi, 0));
    for (LpBackend b : {LpBackend::kDenseSimplex, LpBackend::kClp}) {
      if (delta == 0.0 && b == LpBackend::kClp) continue;
      const auto r = CheckEquilibrium(k, Contacts(ids, Vec2(-std::sin(a), std::cos(a)), mu),
                                      model_.torque_limits(), {b});
      if (delta <= 0.0) {
        EXPECT_TRUE(r.feasible) << delta << " backend " << static_cast<int>(b) << " " << r.reason;
      } else {
        EXPECT_FALSE(r.feasible) << delta;
        EXPECT_EQ(r.verdict, Verdict::kFriction) << r.reason;
        EXPECT_THAT(r.reason, HasSubstr("friction"));
      }
    }
  }
  // Frictionless ground still holds an upright stance (vertical forces only)...
  kinematics::Kinematics up(model_, Q(0, 0, 0, 0, 0, kPi / 2, 0));
  EXPECT_TRUE(CheckEquilibrium(up, Contacts({s5::kHeel, s5::kToe}, Vec2::UnitY(), 0.0),
                               model_.torque_limits())
                  .feasible);
  // ...and every force stays inside its cone.
  const auto r = CheckEquilibrium(up, Contacts({s5::kHeel, s5::kToe}, Vec2::UnitY(), 0.3),
                                  model_.torque_limits());
  for (const Vec2& f : r.forces) {
    EXPECT_GE(f.y(), -1e-9);
    EXPECT_LE(std::abs(f.x()), 0.3 * f.y() + 1e-9);
  }
}

TEST_F(Skeleton5Statics, SlidingTheToeForwardNeedsTheCentreOfMassOverTheRearHalf) {
  // Heel sticks, toe slides forward: the toe force leans back on its cone edge, and the heel's
  // friction must hold it, which works iff x_com <= sole / 2 (derived in the comment below).
  // Sum fx: f_heel,x = mu L; sum fz: N_heel = W - L; moment about heel: sole L = W x_com;
  // |f_heel,x| <= mu N_heel  <=>  L <= W / 2  <=>  x_com <= sole / 2.
  int checked_yes = 0, checked_no = 0;
  for (double hip = 0.0; hip > -0.6; hip -= 0.05) {
    kinematics::Kinematics k(model_, Q(0, 0, 0, 0, hip, kPi / 2, 0));
    const double xc = k.CenterOfMass().x();
    if (xc < 0.0 || xc > s5::kSole || std::abs(xc - s5::kSole / 2) < 1e-3) continue;
    const auto stand = CheckEquilibrium(k, Contacts({s5::kHeel, s5::kToe}), model_.torque_limits());
    ASSERT_TRUE(stand.feasible) << stand.reason;
    const auto slide =
        CheckSlidable(k, Contacts({s5::kHeel, s5::kToe}), 1, Vec2(1, 0), model_.torque_limits());
    EXPECT_EQ(slide.feasible, xc <= s5::kSole / 2) << "x_com " << xc << " " << slide.reason;
    if (slide.feasible) {
      ++checked_yes;
      const Vec2 f = slide.forces[1];
      EXPECT_NEAR(f.x(), -0.6 * f.y(), 1e-9);  // on the edge opposing the motion
    } else {
      ++checked_no;
      EXPECT_EQ(slide.verdict, Verdict::kFriction);
    }
  }
  EXPECT_GT(checked_yes, 0);
  EXPECT_GT(checked_no, 0);
  kinematics::Kinematics k(model_, Q(0, 0, 0, 0, 0, kPi / 2, 0));
  EXPECT_EQ(CheckSlidable(k, Contacts({s5::kHeel, s5::kToe}), 1, Vec2(0, 1), model_.torque_limits())
                .verdict,
            Verdict::kInvalid);
}

}  // namespace
}  // namespace foothold::statics

namespace foothold::statics {
namespace {

TEST_F(Skeleton5Statics, UprightStandingIsMarginal) {
  // Straight and upright with hanging arms, every centre of mass is above the heel: balanced,
  // with all the weight on the heel and none on the toe, at the edge of the support.
  kinematics::Kinematics k(model_, Q(0, 0, 0, 0, 0, 0, 0));
  EXPECT_NEAR(k.CenterOfMass().x(), 0.0, 1e-12);
  const auto r = CheckEquilibrium(k, Contacts({s5::kHeel, s5::kToe}), model_.torque_limits());
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_NEAR(r.forces[1].y(), 0.0, 1e-9);
  EXPECT_NEAR(r.max_torque_ratio, 0.0, 1e-12);
  // Leaning the torso back a little (hip extension, sole flat) tips it over.
  kinematics::Kinematics back(model_, Q(0, 0, 0, 0, 0.01, 0, 0));
  EXPECT_EQ(CheckEquilibrium(back, Contacts({s5::kHeel, s5::kToe}), model_.torque_limits()).verdict,
            Verdict::kSupport);
}

TEST_F(Skeleton5Statics, ContactsTakeNormalAndFrictionFromTheSurface) {
  auto room = geometry::ParseSurfaceJson(R"({"name": "r", "friction": 0.4, "loops": [
      {"polygon": [[-2,0],[2,0],[2,3],[-2,3]], "free": "inside"}]})");
  ASSERT_TRUE(room.ok()) << room.status();
  // Standing at x = 0 on the floor: normals up, friction from the surface.
  kinematics::Kinematics k(model_, Q(0, 0, 0, 0, -0.3, kPi / 2, 0));
  const auto contacts = ContactsOnSurface(k, *room, {s5::kHeel, s5::kToe});
  ASSERT_EQ(contacts.size(), 2u);
  for (const auto& c : contacts) {
    EXPECT_NEAR((c.normal - Vec2::UnitY()).norm(), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(c.friction, 0.4);
  }
  EXPECT_TRUE(CheckEquilibrium(k, contacts, model_.torque_limits()).feasible);
}

}  // namespace
}  // namespace foothold::statics
