#include "core/statics/feasible.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <numbers>

#include "core/geometry/surface_json.h"
#include "core/ik/ik.h"
#include "core/robot/skeleton5.h"

namespace foothold::statics {
namespace {

namespace s5 = robot::skeleton5;
using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;

class Feasible : public ::testing::Test {
 protected:
  void SetUp() override {
    auto m = s5::Load(FOOTHOLD_DEPLOY_DIR);
    ASSERT_TRUE(m.ok()) << m.status();
    model_ = *m;
    auto g = geometry::ParseSurfaceJson(
        R"({"name": "flat", "loops": [{"profile": [[-5, 0], [5, 0]]}]})");
    ASSERT_TRUE(g.ok()) << g.status();
    ground_ = std::make_unique<geometry::Surface>(*g);
  }
  Eigen::VectorXd Q(double pitch, double knee, double hip, double shoulder, double elbow) {
    Eigen::VectorXd q(7);
    q << 0, 0, pitch, knee, hip, shoulder, elbow;
    return q;
  }
  robot::RobotModel model_;
  std::unique_ptr<geometry::Surface> ground_;
};

TEST_F(Feasible, StandingWithArmsForwardAndLyingFlat) {
  kinematics::Kinematics stand(model_, Q(0, 0, 0, kPi / 2, 0));
  const auto r = CheckFeasible(stand, *ground_, {s5::kHeel, s5::kToe}, model_.torque_limits());
  EXPECT_TRUE(r.feasible) << r.reason;
  kinematics::Kinematics lie(model_, Q(kPi / 2, 0, 0, kPi, 0));
  const auto l = CheckFeasible(lie, *ground_,
                               {s5::kHeel, s5::kKneeContact, s5::kHipContact, s5::kShoulderContact,
                                s5::kElbowContact, s5::kHandContact},
                               model_.torque_limits());
  EXPECT_TRUE(l.feasible) << l.reason;
  EXPECT_NEAR(l.equilibrium.max_torque_ratio, 0.0, 1e-9);
}

TEST_F(Feasible, NamesTheFirstFailingCondition) {
  Eigen::VectorXd q = Q(0, -0.1, 0, kPi / 2, 0);  // knee hyperextended
  kinematics::Kinematics bad(model_, q);
  EXPECT_THAT(CheckFeasible(bad, *ground_, {s5::kHeel, s5::kToe}, model_.torque_limits()).reason,
              HasSubstr("joint knee"));
  kinematics::Kinematics stand(model_, Q(0, 0, 0, kPi / 2, 0));
  EXPECT_THAT(CheckFeasible(stand, *ground_, {s5::kHeel}, model_.torque_limits()).reason,
              HasSubstr("link shin"));  // the sole is on the floor but the toe is not active
  kinematics::Kinematics lean(model_, Q(0, 0, -1.5, 0, 0));
  EXPECT_THAT(CheckFeasible(lean, *ground_, {s5::kHeel, s5::kToe}, model_.torque_limits()).reason,
              HasSubstr("centre of mass outside support"));
  Eigen::VectorXd weak = model_.torque_limits();
  weak[s5::kShoulder] = 1.0;
  EXPECT_THAT(CheckFeasible(stand, *ground_, {s5::kHeel, s5::kToe}, weak).reason,
              HasSubstr("torque limit of shoulder exceeded"));
}

}  // namespace
}  // namespace foothold::statics

namespace foothold::statics {
namespace {

TEST_F(Feasible, IkPlacedPosesInTheThesisRoomAreFeasible) {
  // The deployed thesis room: a 10 x 5 room (floor from (0,0) to (10,0), s = x) with a round
  // obstacle. Poses placed by the IK at arc lengths on the floor pass the whole Feasible test.
  auto room = geometry::ParseSurfaceJson(R"({"name": "thesis-room", "loops": [
      {"polygon": [[0,0],[10,0],[10,5],[0,5]], "free": "inside"},
      {"circle": {"center": [5,2.5], "radius": 1.5}, "free": "outside"}],
      "friction": 0.6, "theta_max_deg": 15})");
  ASSERT_TRUE(room.ok()) << room.status();
  // Standing at x = 2 with the arms forward.
  Eigen::VectorXd seed = Q(0.1, 0.1, -0.1, 1.4, 0.2);
  seed.head<2>() << 2.1, 0.05;
  const auto stand =
      ik::SolveIkOnSurface(model_, *room, {{s5::kHeel, 2.0}, {s5::kToe, 2.12}}, seed);
  ASSERT_TRUE(stand.converged) << stand.reason;
  kinematics::Kinematics ks(model_, stand.q);
  const auto fs = CheckFeasible(ks, *room, {s5::kHeel, s5::kToe}, model_.torque_limits());
  EXPECT_TRUE(fs.feasible) << fs.reason;
  // Lying on the back from x = 8 (heel) towards x = 6.5 (hand), six contacts.
  Eigen::VectorXd lie_seed = Q(kPi / 2 + 0.05, 0.05, 0.05, 3.0, 0.05);
  lie_seed.head<2>() << 8.0, 0.02;
  const std::vector<ik::SurfaceTarget> lying = {
      {s5::kHeel, 8.0},          {s5::kKneeContact, 7.75},
      {s5::kHipContact, 7.5},    {s5::kShoulderContact, 7.0},
      {s5::kElbowContact, 6.75}, {s5::kHandContact, 6.5}};
  const auto lie = ik::SolveIkOnSurface(model_, *room, lying, lie_seed);
  ASSERT_TRUE(lie.converged) << lie.reason;
  kinematics::Kinematics kl(model_, lie.q);
  const auto fl = CheckFeasible(kl, *room,
                                {s5::kHeel, s5::kKneeContact, s5::kHipContact, s5::kShoulderContact,
                                 s5::kElbowContact, s5::kHandContact},
                                model_.torque_limits());
  EXPECT_TRUE(fl.feasible) << fl.reason;
  EXPECT_NEAR(fl.equilibrium.max_torque_ratio, 0.0, 1e-7);
}

}  // namespace
}  // namespace foothold::statics
