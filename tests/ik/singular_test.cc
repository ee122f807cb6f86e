#include "core/ik/singular.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/kinematics/kinematics.h"
#include "tests/ik/test_robot.h"

namespace foothold::ik {
namespace {

namespace s5 = robot::skeleton5;
using testing::Q;
constexpr double kPi = std::numbers::pi;

TEST(Singular, StraightAnglesOfSkeleton5) {
  const auto m = testing::Skeleton();
  EXPECT_NEAR(*StraightAngle(m, s5::kKnee), 0.0, 1e-12);
  EXPECT_NEAR(*StraightAngle(m, s5::kHip), 0.0, 1e-12);
  EXPECT_NEAR(*StraightAngle(m, s5::kShoulder), kPi, 1e-9);
  EXPECT_NEAR(*StraightAngle(m, s5::kElbow), 0.0, 1e-12);
}

TEST(Singular, CandidatesHaveStraightJointsAndMeetTheTargets) {
  const auto m = testing::Skeleton();
  // Kneeling-like sample: knee and hand on the floor.
  const std::vector<PointTarget> targets = {{s5::kKneeContact, Vec2(0, 0)},
                                            {s5::kHandContact, Vec2(0.7, 0)}};
  const std::vector<Eigen::VectorXd> seeds = {
      AnchorSeed(m, Q(0, 0, -1.2, 1.5, -1.0, 1.0, 0.3), s5::kKneeContact, Vec2(0, 0)),
      AnchorSeed(m, Q(0, 0, -1.5, 1.2, -0.6, 0.8, 0.5), s5::kKneeContact, Vec2(0, 0))};
  const auto cands = SingularCandidates(m, targets, seeds);
  ASSERT_FALSE(cands.empty());
  int straight_knee = 0, straight_elbow = 0;
  for (const Eigen::VectorXd& q : cands) {
    kinematics::Kinematics k(m, q);
    for (const PointTarget& t : targets) {
      EXPECT_LE((k.ContactPosition(t.contact) - t.position).norm(), 1e-9);
    }
    straight_knee += std::abs(q[3 + s5::kKnee]) < 1e-12;
    straight_elbow += std::abs(q[3 + s5::kElbow]) < 1e-12;
    for (size_t i = 0; i < cands.size(); ++i) {
      if (&cands[i] != &q) {
        EXPECT_GT((cands[i] - q).lpNorm<Eigen::Infinity>(), 1e-6);
      }
    }
  }
  EXPECT_GT(straight_knee, 0);
  EXPECT_GT(straight_elbow, 0);
  // Deterministic: the same inputs give the same candidates.
  const auto again = SingularCandidates(m, targets, seeds);
  ASSERT_EQ(again.size(), cands.size());
  for (size_t i = 0; i < cands.size(); ++i) EXPECT_EQ(again[i], cands[i]);
}

}  // namespace
}  // namespace foothold::ik
