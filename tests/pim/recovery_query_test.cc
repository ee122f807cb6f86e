// The core recovery query (recovery_query.h): a query as a user states it, checked field by
// field, answered on the shared step-0.3 flat map; a "no path" names the joints that block it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/pim/internal/answer.h"
#include "core/pim/internal/named_poses.h"
#include "tests/pim/test_data.h"

namespace foothold::pim {
namespace {

class RecoveryQueryTest : public ::testing::Test {
 protected:
  const World& world_ = SharedWorld("flat", 0.3, SelectParams{}.per_sample);
  absl::StatusOr<RecoveryAnswer> Answer(const RecoveryQuery& q) const {
    return AnswerRecoveryQuery(world_.map, world_.model, world_.ground, q);
  }
  // A bad query: InvalidArgument, marked as a field error, the message starting with `field`.
  void ExpectFieldError(const RecoveryQuery& q, const std::string& field) const {
    absl::StatusOr<RecoveryAnswer> a = Answer(q);
    ASSERT_FALSE(a.ok()) << field;
    EXPECT_EQ(a.status().code(), absl::StatusCode::kInvalidArgument) << a.status();
    EXPECT_TRUE(IsQueryFieldError(a.status())) << a.status();
    EXPECT_EQ(std::string(a.status().message()).rfind(field, 0), 0u) << a.status();
  }
};

TEST_F(RecoveryQueryTest, ANamedStartGetsUpUnderLimitsByJointName) {
  RecoveryQuery q;
  q.start = std::string("prone");
  q.torque_limits["elbow"] = 12.0;
  absl::StatusOr<RecoveryAnswer> a = Answer(q);
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(a->plan.feasible) << a->plan.reason;
  EXPECT_EQ(a->limits.size(), 4);
  EXPECT_EQ(a->limits[3], 12.0);
  EXPECT_EQ(a->limits[0], world_.map.info().build_limits[0]);
  for (const Waypoint& w : a->plan.waypoints) EXPECT_LE(std::abs(w.torque[3]), 12.0 * (1 + 1e-9));
  EXPECT_EQ(a->plan.stability_margin, world_.map.info().stability_margin);
  // The same start as a configuration gives the same plan.
  RecoveryQuery as_q = q;
  as_q.start = a->plan.waypoints.front().q;
  absl::StatusOr<RecoveryAnswer> b = Answer(as_q);
  ASSERT_TRUE(b.ok()) << b.status();
  EXPECT_EQ(b->plan.waypoints.size(), a->plan.waypoints.size());
}

TEST_F(RecoveryQueryTest, ANoPathNamesTheJointsThatBlockIt) {
  RecoveryQuery q;
  q.start = std::string("prone");
  q.torque_limits["hip"] = 20.0;
  absl::StatusOr<RecoveryAnswer> a = Answer(q);
  ASSERT_TRUE(a.ok()) << a.status();
  EXPECT_EQ(a->plan.failure, Failure::kNoPath);
  ASSERT_EQ(a->blocking_joints.size(), 1u);
  EXPECT_EQ(a->blocking_joints[0], 1);
  EXPECT_NE(a->plan.reason.find("with hip at the build limit it would plan"), std::string::npos)
      << a->plan.reason;
}

TEST_F(RecoveryQueryTest, EveryBadFieldIsNamed) {
  RecoveryQuery q;
  q.start = std::string("sideways");
  ExpectFieldError(q, "start_named");
  q.start = Eigen::VectorXd::Zero(3);
  ExpectFieldError(q, "start_q");
  Eigen::VectorXd nan = *NamedPose(world_.model, world_.ground, "prone");
  nan[4] = std::nan("");
  q.start = nan;
  ExpectFieldError(q, "start_q[4]");
  q.start = std::string("prone");
  q.goal = Eigen::VectorXd::Zero(2);
  ExpectFieldError(q, "goal_q");
  q.goal.reset();
  RecoveryQuery limits = q;
  limits.torque_limits["wrist"] = 3;
  ExpectFieldError(limits, "torque_limits");
  limits.torque_limits = {{"elbow", -1}};
  ExpectFieldError(limits, "torque_limits[elbow]");
  limits.torque_limits = {{"elbow", 150}};
  ExpectFieldError(limits, "torque_limits[elbow]");
  RecoveryQuery other = q;
  other.resolution = 0.0;
  ExpectFieldError(other, "resolution");
  other = q;
  other.upright_tolerance_deg = 90;
  ExpectFieldError(other, "upright_tolerance_deg");
  other = q;
  other.stability_margin = world_.map.info().stability_margin + 0.01;
  ExpectFieldError(other, "stability_margin");
  other.stability_margin = -0.01;
  ExpectFieldError(other, "stability_margin");
  other = q;
  other.settle_tolerance = 1.0;
  ExpectFieldError(other, "settle_tolerance");
  // The planner's own refusals are not field errors of the query.
  Eigen::VectorXd floating = *NamedPose(world_.model, world_.ground, "prone");
  floating[1] += 0.5;
  q.start = floating;
  absl::StatusOr<RecoveryAnswer> a = Answer(q);
  EXPECT_EQ(a.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_FALSE(IsQueryFieldError(a.status())) << a.status();
}

}  // namespace
}  // namespace foothold::pim
