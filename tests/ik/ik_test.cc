#include "core/ik/ik.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/kinematics/kinematics.h"
#include "tests/ik/test_robot.h"

namespace foothold::ik {
namespace {

namespace s5 = robot::skeleton5;
using ::testing::HasSubstr;
using testing::Q;
constexpr double kPi = std::numbers::pi;

bool WithinLimits(const robot::RobotModel& m, const Eigen::VectorXd& q) {
  for (int j = 0; j < m.num_joints(); ++j) {
    if (q[3 + j] < m.joints()[j].lower || q[3 + j] > m.joints()[j].upper) return false;
  }
  return true;
}

TEST(Ik, StandsOnHeelAndToeFromAPerturbedSeed) {
  const auto m = testing::Skeleton();
  const auto r = SolveIk(m, {{s5::kHeel, Vec2(0, 0)}, {s5::kToe, Vec2(0.12, 0)}},
                         Q(0.1, 0.05, 0.3, 0.2, -0.1, 0.3, 0.2));
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_LE(r.error, 1e-9);
  EXPECT_TRUE(WithinLimits(m, r.q));
  kinematics::Kinematics k(m, r.q);
  EXPECT_NEAR(k.link_frame(0).angle, 0.0, 1e-8);  // sole flat means the shin is upright
}

TEST(Ik, ConvergesOnReachableSamplesFromNearbySeeds) {
  // Samples made by forward kinematics of random in-limit poses are reachable by construction.
  const auto m = testing::Skeleton();
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int converged = 0, total = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::VectorXd truth(7);
    truth << u(rng), u(rng), (2 * u(rng) - 1) * kPi, 0, 0, 0, 0;
    for (int j = 0; j < 4; ++j) {
      truth[3 + j] = m.joints()[j].lower + u(rng) * (m.joints()[j].upper - m.joints()[j].lower);
    }
    kinematics::Kinematics k(m, truth);
    std::vector<PointTarget> targets;
    for (int c = 0; c < m.num_contacts(); ++c) {
      if (u(rng) < 0.35) targets.push_back({c, k.ContactPosition(c)});
    }
    if (targets.empty()) continue;
    Eigen::VectorXd seed = truth;
    for (int i = 0; i < 7; ++i) seed[i] += 0.3 * (2 * u(rng) - 1);
    const auto r = SolveIk(m, targets, seed);
    ++total;
    if (r.converged) {
      ++converged;
      EXPECT_TRUE(WithinLimits(m, r.q));
      kinematics::Kinematics kr(m, r.q);
      for (const PointTarget& t : targets) {
        EXPECT_LE((kr.ContactPosition(t.contact) - t.position).norm(), 1e-9);
      }
    } else {
      EXPECT_FALSE(r.reason.empty());
    }
  }
  std::printf("converged %d of %d\n", converged, total);
  EXPECT_GE(converged, 0.97 * total);
}

TEST(Ik, FailsCleanlyWhenUnreachable) {
  const auto m = testing::Skeleton();
  // Farther apart than the whole body is long: rejected before iterating.
  const auto far =
      SolveIk(m, {{s5::kHeel, Vec2(0, 0)}, {s5::kHandContact, Vec2(3, 0)}}, Q(0, 0, 0, 0, 0, 0, 0));
  EXPECT_FALSE(far.converged);
  EXPECT_EQ(far.iterations, 0);
  EXPECT_THAT(far.reason, HasSubstr("unreachable: targets of heel and hand are 3.0000 m apart"));
  // Heel and toe are one rigid sole.
  const auto sole =
      SolveIk(m, {{s5::kHeel, Vec2(0, 0)}, {s5::kToe, Vec2(0.2, 0)}}, Q(0, 0, 0, 0, 0, 0, 0));
  EXPECT_FALSE(sole.converged);
  EXPECT_THAT(sole.reason, HasSubstr("on one link"));
  // Within reach but only with a hyperextended knee (hip in front of an upright shin).
  const auto knee = SolveIk(
      m, {{s5::kHeel, Vec2(0, 0)}, {s5::kToe, Vec2(0.12, 0)}, {s5::kHipContact, Vec2(0.2, 0.4)}},
      Q(0, 0, 0, 0.3, 0, 0, 0));
  EXPECT_FALSE(knee.converged);
  EXPECT_FALSE(knee.reason.empty());
  EXPECT_TRUE(WithinLimits(m, knee.q));
  EXPECT_GT(knee.error, 1e-3);
}

TEST(Ik, LockedJointsKeepTheirSeedValue) {
  const auto m = testing::Skeleton();
  IkOptions o;
  o.locked_joints = {s5::kKnee, s5::kElbow};
  const auto r = SolveIk(m, {{s5::kHeel, Vec2(0, 0)}, {s5::kHandContact, Vec2(-0.9, 0)}},
                         Q(0, 0, 1.0, 0.0, -0.5, 2.0, 0.0), o);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_EQ(r.q[3 + s5::kKnee], 0.0);
  EXPECT_EQ(r.q[3 + s5::kElbow], 0.0);
}

TEST(Ik, PlacesContactsAtArcLengthsOnAProfileAndOnARoom) {
  const auto m = testing::Skeleton();
  const auto ground = testing::FlatGround();
  // The profile starts at x = -5: s = 5 is x = 0.
  const auto r = SolveIkOnSurface(m, ground, {{s5::kHeel, 5.0}, {s5::kToe, 5.12}},
                                  Q(0, 0.1, 0.2, 0.3, 0, 0, 0));
  ASSERT_TRUE(r.converged) << r.reason;
  kinematics::Kinematics k(m, r.q);
  EXPECT_NEAR(k.ContactPosition(s5::kToe).x(), 0.12, 1e-9);
  // In the thesis room (10 x 5, counter-clockwise from (0,0)): lying on the floor with the heel
  // at s = 2 and the hand at s = 0.6, seeded roughly lying on the back.
  const auto room = testing::Surface(
      R"({"name": "room", "loops": [{"polygon": [[0,0],[10,0],[10,5],[0,5]], "free": "inside"}]})");
  const auto lie =
      SolveIkOnSurface(m, room, {{s5::kHeel, 2.0}, {s5::kHandContact, 0.6}},
                       AnchorSeed(m, Q(0, 0, kPi / 2, 0.1, 0.1, 3.0, 0.1), s5::kHeel, Vec2(2, 0)));
  ASSERT_TRUE(lie.converged) << lie.reason;
  kinematics::Kinematics kl(m, lie.q);
  EXPECT_NEAR((kl.ContactPosition(s5::kHandContact) - Vec2(0.6, 0)).norm(), 0.0, 1e-9);
}

TEST(Ik, AnchorSeedMovesTheBaseOnly) {
  const auto m = testing::Skeleton();
  const Eigen::VectorXd q =
      AnchorSeed(m, Q(0, 0, 0.4, 0.5, -0.2, 1.0, 0.3), s5::kHandContact, Vec2(1, 2));
  kinematics::Kinematics k(m, q);
  EXPECT_NEAR((k.ContactPosition(s5::kHandContact) - Vec2(1, 2)).norm(), 0.0, 1e-12);
  EXPECT_EQ(q[2], 0.4);
  EXPECT_EQ(q[4], -0.2);
}

}  // namespace
}  // namespace foothold::ik

namespace foothold::ik {
namespace {

TEST(Ik, HandsOnACircleAcrossItsSeam) {
  // Standing on a floor under a hoop; both hands' targets straddle the circle's seam at (r, 0)
  // relative to its centre, which arc lengths wrap around.
  const auto m = testing::Skeleton();
  const auto s = testing::Surface(R"({"name": "hoop", "loops": [
      {"polygon": [[-3,0],[3,0],[3,3],[-3,3]], "free": "inside"},
      {"circle": {"center": [0.3, 1.0], "radius": 0.15}, "free": "outside"}]})");
  const double hoop = s.loop_length(1);
  // The hand 0.02 m before the hoop's seam, the heel and toe on the floor at x = 0 and 0.12.
  const geometry::SurfacePoint hand = s.PointOnLoop(1, hoop - 0.02);
  const auto r = SolveIkOnSurface(m, s,
                                  {{robot::skeleton5::kHeel, 3.0},
                                   {robot::skeleton5::kToe, 3.12},
                                   {robot::skeleton5::kHandContact, hand.s}},
                                  testing::Q(0, 0, 0, 0, 0, 1.8, 0.5));
  ASSERT_TRUE(r.converged) << r.reason;
  kinematics::Kinematics k(m, r.q);
  EXPECT_NEAR((k.ContactPosition(robot::skeleton5::kHandContact) - hand.position).norm(), 0.0,
              1e-9);
}

}  // namespace
}  // namespace foothold::ik
