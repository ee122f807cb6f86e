#include "core/robot/model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "core/robot/skeleton5.h"

namespace foothold::robot {
namespace {

using ::testing::HasSubstr;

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

// Issue 15, defect 1: a link of 1e308 kg made every torque ratio NaN and the daemon crashed in
// the statics. Every number has a physical range, and the message names the field and it.
TEST(MakeRobotModel, RefusesNumbersOutsideTheirPhysicalRange) {
  const std::vector<Link> links = {{"a", 1.0, Vec2(0, 0.5), 0.1}, {"b", 1.0, Vec2(0, 0.5), 0.1}};
  const Joint j{"j", Vec2(0, 1), 0, 1, -1, 1, 10};
  const std::vector<ContactPoint> tip = {{"tip", 1, Vec2(0, 1)}};
  auto message = [](const absl::StatusOr<RobotModel>& m) {
    EXPECT_FALSE(m.ok());
    return m.ok() ? std::string() : std::string(m.status().message());
  };
  auto with_link = [&](Link l) {
    std::vector<Link> out = links;
    out[1] = l;
    return MakeRobotModel("r", out, {j}, tip, 0.5);
  };
  auto with_joint = [&](Joint k) { return MakeRobotModel("r", links, {k}, tip, 0.5); };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double mass : {1e308, 2e307, 1e5, nan, 1e-9, -1.0}) {
    EXPECT_THAT(message(with_link({"b", mass, Vec2(0, 0.5), 0.1})),
                HasSubstr("link 'b' must have a positive mass in [1e-06, 10000] kg, got"))
        << mass;
  }
  EXPECT_THAT(message(with_link({"b", 1.0, Vec2(0, 0.5), 1e6})),
              HasSubstr("link 'b' inertia must be in [0, 10000] kg m^2, got 1e+06"));
  EXPECT_THAT(message(with_link({"b", 1.0, Vec2(0, 1e3), 0.1})),
              HasSubstr("link 'b' centre of mass must be finite and within 100 m"));
  Joint far = j;
  far.origin = Vec2(1e9, 0);
  EXPECT_THAT(message(with_joint(far)),
              HasSubstr("joint 'j' origin must be finite and within 100 m"));
  for (double limit : {1e-320, 1e-4, 1e5, 1e20, inf, nan}) {
    Joint t = j;
    t.torque_limit = limit;
    EXPECT_THAT(message(with_joint(t)),
                HasSubstr("joint 'j' torque limit must be in [0.001, 10000] Nm"))
        << limit;
  }
  Joint wide = j;
  wide.upper = 100;
  EXPECT_THAT(message(with_joint(wide)), HasSubstr("joint 'j' limits must satisfy lower <= upper"));
  Joint half_open = j;
  half_open.upper = inf;
  EXPECT_THAT(message(with_joint(half_open)), HasSubstr("or both be infinite"));
  Joint continuous = j;
  continuous.lower = -inf;
  continuous.upper = inf;
  EXPECT_TRUE(with_joint(continuous).ok());
  EXPECT_THAT(message(MakeRobotModel("r", links, {j}, {{"tip", 1, Vec2(nan, 0)}}, 0.5)),
              HasSubstr("contact 'tip' position must be finite"));
  EXPECT_THAT(message(MakeRobotModel("r", links, {j}, tip, 50.0)),
              HasSubstr("friction must be in [0, 10], got 50"));
}

TEST(MakeRobotModel, BoundsTheRobotsSize) {
  auto chain = [](int joints, int contacts) {
    std::vector<Link> links;
    std::vector<Joint> js;
    std::vector<ContactPoint> cs;
    for (int i = 0; i <= joints; ++i)
      links.push_back({"l" + std::to_string(i), 1.0, Vec2(0, 0.05), 0.0});
    for (int i = 0; i < joints; ++i)
      js.push_back({"j" + std::to_string(i), Vec2(0, 0.1), 0, 1, -1, 1, 10});
    for (int i = 0; i < contacts; ++i)
      cs.push_back({"c" + std::to_string(i), 0, Vec2(0.01 * i, 0)});
    return MakeRobotModel("chain", links, js, cs, 0.5);
  };
  EXPECT_TRUE(chain(kMaxJoints, kMaxContacts).ok());
  for (int n : {kMaxJoints + 1, 50, 1000}) {
    absl::StatusOr<RobotModel> m = chain(n, 2);
    ASSERT_FALSE(m.ok()) << n;
    EXPECT_THAT(std::string(m.status().message()),
                HasSubstr(std::to_string(n) + " joints; at most 32 are supported"));
  }
  absl::StatusOr<RobotModel> many = chain(4, kMaxContacts + 1);
  ASSERT_FALSE(many.ok());
  EXPECT_THAT(std::string(many.status().message()), HasSubstr("17 contact points; at most 16"));
}

// Names go into every message about their item: they are bounded, and quoted bounded.
TEST(MakeRobotModel, NamesAreShortPrintableAndQuotedBounded) {
  const std::vector<Link> links = {{"a", 1.0, Vec2(0, 0.5), 0.1}, {"b", 1.0, Vec2(0, 0.5), 0.1}};
  const Joint j{std::string(1 << 20, 'k'), Vec2(0, 1), 0, 1, -1, 1, 10};
  absl::StatusOr<RobotModel> m = MakeRobotModel("r", links, {j}, {}, 0.5);
  ASSERT_FALSE(m.ok());
  EXPECT_LT(m.status().message().size(), 300u) << m.status().message().substr(0, 300);
  EXPECT_THAT(std::string(m.status().message()),
              HasSubstr("(1048576 bytes) must be 1 to 64 bytes"));
  Joint tab = j;
  tab.name = "kn\nee";
  tab.name[2] = '\n';
  m = MakeRobotModel("r", links, {tab}, {}, 0.5);
  ASSERT_FALSE(m.ok());
  EXPECT_THAT(std::string(m.status().message()), HasSubstr("'kn\\x0aee'"));
}

}  // namespace
}  // namespace foothold::robot
