#include "core/ik/penetration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "tests/ik/test_robot.h"

namespace foothold::ik {
namespace {

namespace s5 = robot::skeleton5;
using ::testing::HasSubstr;
using testing::Q;
constexpr double kPi = std::numbers::pi;

TEST(Penetration, StandingOnHeelAndToeIsClear) {
  const auto m = testing::Skeleton();
  kinematics::Kinematics k(m, Q(0, 0, 0, 0, 0, 0, 0));
  const auto r = CheckBodyAgainstSurface(k, testing::FlatGround(), {s5::kHeel, s5::kToe});
  EXPECT_TRUE(r.ok) << r.reason;
  // The sole lies on the floor: without the toe active that is not allowed.
  const auto heel_only = CheckBodyAgainstSurface(k, testing::FlatGround(), {s5::kHeel});
  EXPECT_FALSE(heel_only.ok);
  EXPECT_THAT(heel_only.reason, HasSubstr("link shin"));
}

TEST(Penetration, LyingFlatTouchesOnlyBetweenActiveContacts) {
  const auto m = testing::Skeleton();
  kinematics::Kinematics k(m, Q(0, 0, kPi / 2, 0, 0, kPi, 0));
  const std::vector<int> all = {s5::kHeel,         s5::kKneeContact,
                                s5::kHipContact,   s5::kShoulderContact,
                                s5::kElbowContact, s5::kHandContact};
  EXPECT_TRUE(CheckBodyAgainstSurface(k, testing::FlatGround(), all).ok);
  // Only heel and hand active: the knee, hip, ... lie on the floor without being contacts.
  const auto r = CheckBodyAgainstSurface(k, testing::FlatGround(), {s5::kHeel, s5::kHandContact});
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.reason, HasSubstr("touches the surface"));
}

TEST(Penetration, SinkingAndFloatingAreReported) {
  const auto m = testing::Skeleton();
  // Tilted forward on the heel: the toe goes under the floor.
  kinematics::Kinematics tilt(m, Q(0, 0, -0.2, 0, 0, 0, 0));
  const auto sunk = CheckBodyAgainstSurface(tilt, testing::FlatGround(), {s5::kHeel});
  EXPECT_FALSE(sunk.ok);
  EXPECT_THAT(sunk.reason, HasSubstr("inside an obstacle"));
  // An active contact must be on the surface.
  kinematics::Kinematics up(m, Q(0, 0, 0, 0, 0, 0, 0));
  const auto off =
      CheckBodyAgainstSurface(up, testing::FlatGround(), {s5::kHeel, s5::kToe, s5::kHandContact});
  EXPECT_FALSE(off.ok);
  EXPECT_THAT(off.reason, HasSubstr("active contact hand is 0.5 m off the surface"));
}

TEST(Penetration, ALinkThroughAThinWallPenetratesWithBothEndsClear) {
  const auto m = testing::Skeleton();
  // A thin wall 0.9 m high at x in [0.3, 0.35]; the forearm passes through it while the elbow
  // and the hand are both in free space.
  const auto wall = testing::Surface(R"({"name": "wall", "loops": [{"profile":
      [[-5, 0], [0.3, 0], [0.3, 0.9], [0.35, 0.9], [0.35, 0], [5, 0]]}]})");
  kinematics::Kinematics k(m, Q(0, 0, 0, 0, 0, kPi / 3, 0));
  ASSERT_LT(k.ContactPosition(s5::kElbowContact).x(), 0.3);
  ASSERT_GT(k.ContactPosition(s5::kHandContact).x(), 0.35);
  const auto r = CheckBodyAgainstSurface(k, wall, {s5::kHeel, s5::kToe});
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.reason, HasSubstr("link forearm penetrates the surface"));
  // With the arm hanging it is clear.
  kinematics::Kinematics hang(m, Q(0, 0, 0, 0, 0, 0, 0));
  EXPECT_TRUE(CheckBodyAgainstSurface(hang, wall, {s5::kHeel, s5::kToe}).ok);
}

TEST(Penetration, ACircleObstacleIsRespected) {
  const auto m = testing::Skeleton();
  const auto room = testing::Surface(R"({"name": "r", "loops": [
      {"polygon": [[-3,0],[3,0],[3,3],[-3,3]], "free": "inside"},
      {"circle": {"center": [0.3, 0.8], "radius": 0.1}, "free": "outside"}]})");
  kinematics::Kinematics k(m, Q(0, 0, 0, 0, 0, kPi / 2, 0));  // arm straight forward at z = 1
  EXPECT_TRUE(CheckBodyAgainstSurface(k, room, {s5::kHeel, s5::kToe}).ok);
  kinematics::Kinematics down(m, Q(0, 0, 0, 0, 0, kPi / 2 - 0.4, 0));  // arm lowered through it
  const auto r = CheckBodyAgainstSurface(down, room, {s5::kHeel, s5::kToe});
  EXPECT_FALSE(r.ok) << "arm crosses the circle";
}

}  // namespace
}  // namespace foothold::ik

namespace foothold::ik {
namespace {

TEST(Penetration, AgreesWithDenseSamplingOnRandomPoses) {
  // Random poses over a bumpy profile and around a circular obstacle, no active contacts: the
  // exact check must fail whenever dense sampling finds a point clearly inside, and pass when
  // every sample is clearly outside. Samples are at most 1.25 mm apart and signed distance is
  // 1-Lipschitz, so "every sample > 1 mm" really means the segment is clear.
  const auto m = testing::Skeleton();
  const auto s = testing::Surface(R"({"name": "bumps", "loops": [
      {"polygon": [[-4,-1],[4,-1],[4,3],[-4,3]], "free": "inside"},
      {"polygon": [[-0.6,-0.2],[-0.2,0.3],[0.1,-0.1],[0.5,0.4],[0.8,-0.3]], "free": "outside"},
      {"circle": {"center": [0.0, 1.2], "radius": 0.25}, "free": "outside"}]})");
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int inside = 0, clear = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Eigen::VectorXd q(7);
    q << 2.4 * u(rng) - 1.2, 1.6 * u(rng) - 0.4, 2 * kPi * u(rng), 0, 0, 0, 0;
    for (int j = 0; j < 4; ++j)
      q[3 + j] = m.joints()[j].lower + u(rng) * (m.joints()[j].upper - m.joints()[j].lower);
    kinematics::Kinematics k(m, q);
    double min_d = 1e9;
    for (const robot::BodySegment& seg : m.body_segments()) {
      const robot::Vec2 a = k.Point(seg.link, seg.a), b = k.Point(seg.link, seg.b);
      for (int i = 0; i <= 400; ++i)
        min_d = std::min(min_d, s.SignedDistance(a + (b - a) * (i / 400.0)));
    }
    const auto r = CheckBodyAgainstSurface(k, s, {});
    if (min_d < -1e-3) {
      ++inside;
      EXPECT_FALSE(r.ok) << "trial " << trial;
    } else if (min_d > 1e-3) {
      ++clear;
      EXPECT_TRUE(r.ok) << "trial " << trial << " " << r.reason;
    }
  }
  EXPECT_GT(inside, 300);
  EXPECT_GT(clear, 300);
}

}  // namespace
}  // namespace foothold::ik
