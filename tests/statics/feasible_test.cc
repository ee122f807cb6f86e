#include "core/statics/feasible.h"

#include <memory>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/geometry/surface_json.h"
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
    auto g = geometry::ParseSurfaceJson(R"({"name": "flat", "loops": [{"profile": [[-5, 0], [5, 0]]}]})");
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
