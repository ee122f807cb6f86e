#include "core/robot/model.h"

#include <gtest/gtest.h>

#include "core/robot/skeleton5.h"

namespace foothold::robot {
namespace {

TEST(Skeleton5, LoadsWithDocumentedParameters) {
  auto m = skeleton5::Load(FOOTHOLD_DEPLOY_DIR);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->name(), "skeleton5");
  ASSERT_EQ(m->num_links(), 5);
  ASSERT_EQ(m->num_joints(), 4);
  ASSERT_EQ(m->num_contacts(), 7);
  EXPECT_EQ(m->num_dofs(), 7);
  EXPECT_DOUBLE_EQ(m->total_mass(), 15.5);
  EXPECT_DOUBLE_EQ(m->default_friction(), skeleton5::kFriction);

  const char* joints[] = {"knee", "hip", "shoulder", "elbow"};
  const double lower[] = {skeleton5::kKneeLower, skeleton5::kHipLower, skeleton5::kShoulderLower,
                          skeleton5::kElbowLower};
  const double upper[] = {skeleton5::kKneeUpper, skeleton5::kHipUpper, skeleton5::kShoulderUpper,
                          skeleton5::kElbowUpper};
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(m->joints()[j].name, joints[j]);
    EXPECT_NEAR(m->joints()[j].lower, lower[j], 1e-9) << joints[j];
    EXPECT_NEAR(m->joints()[j].upper, upper[j], 1e-9) << joints[j];
    EXPECT_DOUBLE_EQ(m->joints()[j].torque_limit, skeleton5::kTorqueLimit);
    EXPECT_DOUBLE_EQ(m->joints()[j].direction, 1.0);
  }
  const double mass[] = {2.0, 3.0, 8.0, 1.5, 1.0};
  const double length[] = {0.25, 0.25, 0.5, 0.25, 0.25};
  const double sign[] = {1, 1, 1, -1, -1};  // arms hang down at q = 0
  for (int l = 0; l < 5; ++l) {
    EXPECT_DOUBLE_EQ(m->links()[l].mass, mass[l]);
    EXPECT_NEAR(m->links()[l].com.y(), sign[l] * length[l] / 2, 1e-12);
    EXPECT_NEAR(m->links()[l].inertia, mass[l] * length[l] * length[l] / 12, 1e-9);
    EXPECT_NEAR(m->distal_point(l).norm(), length[l], 1e-12);
  }
  const char* contacts[] = {"heel", "toe", "knee", "hip", "shoulder", "elbow", "hand"};
  for (int c = 0; c < 7; ++c) EXPECT_EQ(m->contacts()[c].name, contacts[c]);
  EXPECT_EQ(m->FindContact("toe"), skeleton5::kToe);
  EXPECT_EQ(m->FindJoint("elbow"), skeleton5::kElbow);
  EXPECT_FALSE(m->FindLink("tail").has_value());
}

TEST(Skeleton5, BodySegmentsAreTheFiveLinksAndTheSole) {
  auto m = skeleton5::Load(FOOTHOLD_DEPLOY_DIR);
  ASSERT_TRUE(m.ok()) << m.status();
  const auto& segs = m->body_segments();
  ASSERT_EQ(segs.size(), 6u);
  // Every segment end is a designated contact: shin heel-knee, sole heel-toe, thigh knee-hip,
  // torso hip-shoulder, upper arm shoulder-elbow, forearm elbow-hand.
  int pairs[6][2];
  for (int i = 0; i < 6; ++i) {
    pairs[i][0] = segs[i].contact_a;
    pairs[i][1] = segs[i].contact_b;
  }
  const int expected[6][2] = {{0, 2}, {0, 1}, {2, 3}, {3, 4}, {4, 5}, {5, 6}};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(pairs[i][0], expected[i][0]) << i;
    EXPECT_EQ(pairs[i][1], expected[i][1]) << i;
  }
  EXPECT_NEAR((segs[1].b - segs[1].a).norm(), skeleton5::kSole, 1e-12);
}

TEST(MakeRobotModel, RejectsBadModels) {
  std::vector<Link> links = {{"a", 1.0, Vec2(0, 0.5), 0.1}, {"b", 1.0, Vec2(0, 0.5), 0.1}};
  Joint j{"j", Vec2(0, 1), 0, 1, -1, 1, 10};
  EXPECT_TRUE(MakeRobotModel("ok", links, {j}, {}, 0.5).ok());
  EXPECT_FALSE(MakeRobotModel("r", {links[0]}, {}, {}, 0.5).ok());
  auto bad = links;
  bad[1].mass = 0.0;
  auto s = MakeRobotModel("r", bad, {j}, {}, 0.5);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("link 'b' must have a positive mass"), std::string::npos)
      << s.status();
  Joint jl = j;
  jl.lower = 2;
  EXPECT_FALSE(MakeRobotModel("r", links, {jl}, {}, 0.5).ok());
  Joint jt = j;
  jt.torque_limit = 0;
  EXPECT_FALSE(MakeRobotModel("r", links, {jt}, {}, 0.5).ok());
  auto c = MakeRobotModel("r", links, {j}, {{"x", 5, Vec2::Zero()}}, 0.5);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("contact 'x'"), std::string::npos);
  EXPECT_FALSE(MakeRobotModel("r", links, {j}, {}, -0.1).ok());
}

}  // namespace
}  // namespace foothold::robot
