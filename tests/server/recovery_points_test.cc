// The named points of recovery waypoints (server/recovery_points.h): skeleton5's, and the
// rules for names that collide.
#include "server/recovery_points.h"

#include "core/kinematics/kinematics.h"
#include "core/robot/skeleton5.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace foothold::server {
namespace {

using ::testing::ElementsAre;

Eigen::Vector2d At(const google::protobuf::Map<std::string, v1::Vec2>& points,
                   const std::string& name) {
  return {points.at(name).x(), points.at(name).y()};
}

TEST(RecoveryPointsTest, Skeleton5HasEveryPointOnceFromTheFoot) {
  absl::StatusOr<robot::RobotModel> model = robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR);
  ASSERT_TRUE(model.ok()) << model.status();
  const RecoveryPoints points(*model);
  EXPECT_THAT(points.names(),
              ElementsAre("foot", "knee", "hip", "shoulder", "elbow", "hand", "heel", "toe"));
  Eigen::VectorXd q(7);
  q << 0.3, 0.1, 0.4, 0.5, -0.6, 0.7, 0.8;
  google::protobuf::Map<std::string, v1::Vec2> out;
  points.Fill(q, &out);
  ASSERT_EQ(out.size(), 8u);
  const kinematics::Kinematics k(*model, q);
  EXPECT_TRUE(At(out, "foot").isApprox(Eigen::Vector2d(0.3, 0.1)));  // the base origin
  EXPECT_TRUE(At(out, "foot").isApprox(k.ContactPosition(robot::skeleton5::kHeel)));
  EXPECT_TRUE(At(out, "hand").isApprox(k.ContactPosition(robot::skeleton5::kHandContact)));
  for (int j = 0; j < model->num_joints(); ++j) {
    EXPECT_TRUE(At(out, model->joints()[j].name).isApprox(k.JointPosition(j))) << j;
  }
}

// A contact named like a chain point but elsewhere keeps its name; the chain point gets
// another. A chain end without a contact of its name is a point of its own.
TEST(RecoveryPointsTest, ChainPointsGiveWayToContactsOfTheirNameElsewhere) {
  std::vector<robot::Link> links(2);
  links[0] = {"upper", 1.0, {0, 0.25}, 0.01};
  links[1] = {"lower", 1.0, {0, 0.2}, 0.01};
  robot::Joint bend;
  bend.name = "bend";
  bend.origin = {0, 0.5};
  bend.lower = -1;
  bend.upper = 1;
  bend.torque_limit = 10;
  const std::vector<robot::ContactPoint> contacts = {
      {"bend", 0, {0, 0.2}}, {"tip", 1, {0, 0.4}}, {"foot", 0, {0, 0.1}}};
  absl::StatusOr<robot::RobotModel> model =
      robot::MakeRobotModel("arm", links, {bend}, contacts, 0.5);
  ASSERT_TRUE(model.ok()) << model.status();
  const RecoveryPoints points(*model);
  // The distal end is the tip contact's place, but not its name.
  EXPECT_THAT(points.names(), ElementsAre("foot_end", "bend_joint", "hand", "bend", "tip", "foot"));
  google::protobuf::Map<std::string, v1::Vec2> out;
  points.Fill(Eigen::VectorXd::Zero(4), &out);
  EXPECT_TRUE(At(out, "bend_joint").isApprox(Eigen::Vector2d(0, 0.5)));
  EXPECT_TRUE(At(out, "foot_end").isZero());
  EXPECT_TRUE(At(out, "foot").isApprox(Eigen::Vector2d(0, 0.1)));
  EXPECT_TRUE(At(out, "hand").isApprox(At(out, "tip")));
}

}  // namespace
}  // namespace foothold::server
