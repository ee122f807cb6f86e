#include "core/pim/internal/torque_need.h"

#include <gtest/gtest.h>

namespace foothold::pim {
namespace {

// Two joints, build limits 100 Nm. Needs as a pose would record them.
TorqueNeed Need(float ratio, std::vector<float> sufficient, float necessary_fill) {
  TorqueNeed n;
  n.ratio = ratio;
  n.sufficient = std::move(sufficient);
  n.necessary.assign(kNumCaps * n.sufficient.size(), necessary_fill);
  return n;
}

const Eigen::VectorXd kBuild = Eigen::VectorXd::Constant(2, 100.0);

Eigen::VectorXd Limits(double a, double b) { return (Eigen::VectorXd(2) << a, b).finished(); }

TEST(TorqueNeed, UniformMasksAreDecidedExactlyByTheRatio) {
  const TorqueNeed n = Need(0.3f, {30, 25}, 0.0f);
  EXPECT_EQ(Classify(n, Limits(30, 30), kBuild), MaskVerdict::kFeasible);
  EXPECT_EQ(Classify(n, Limits(29, 29), kBuild), MaskVerdict::kInfeasible);
  // Within float rounding of the stored ratio nothing is claimed infeasible.
  EXPECT_NE(Classify(n, Limits(29.99999, 29.99999), kBuild), MaskVerdict::kInfeasible);
}

TEST(TorqueNeed, SufficientTorquesProveFeasibility) {
  const TorqueNeed n = Need(0.5f, {50, 10}, 0.0f);
  EXPECT_EQ(Classify(n, Limits(100, 10), kBuild), MaskVerdict::kFeasible);
}

TEST(TorqueNeed, NecessaryTorquesProveInfeasibilityAndDecideOneWeakJoint) {
  TorqueNeed n = Need(0.5f, {50, 40}, 0.0f);
  // With the other joint at full cap (c = 1), joint 1 needs at least 30 Nm.
  n.necessary[0 * 2 + 1] = 30.0f;
  EXPECT_EQ(Classify(n, Limits(100, 29), kBuild), MaskVerdict::kInfeasible);
  EXPECT_EQ(Classify(n, Limits(100, 31), kBuild), MaskVerdict::kFeasible);
}

TEST(TorqueNeed, UndecidableMasksAskForAnExactCheck) {
  TorqueNeed n = Need(0.5f, {50, 40}, 0.0f);
  for (float& x : n.necessary) x = 35.0f;
  n.necessary[0 * 2 + 1] = 30.0f;  // joint 1, the other at cap 1.0
  for (int c = 2; c < kNumCaps; ++c) n.necessary[c * 2 + 0] = 80.0f;  // joint 0, the other <= 0.25
  // Joint 0 at 70, joint 1 at 31: no stored witness fits (joint 1 needs 35 with joint 0 within
  // 0.5 of build; joint 0 needs 80 with joint 1 within 0.25) and no bound excludes it.
  EXPECT_EQ(Classify(n, Limits(70, 31), kBuild), MaskVerdict::kCheck);
}

TEST(TorqueNeed, AbsorbKeepsTheWorstPose) {
  TorqueNeed motion;
  motion.Absorb(Need(0.2f, {20, 5}, 1.0f));
  motion.Absorb(Need(0.4f, {10, 40}, 3.0f));
  EXPECT_FLOAT_EQ(motion.ratio, 0.4f);
  EXPECT_FLOAT_EQ(motion.sufficient[0], 20.0f);
  EXPECT_FLOAT_EQ(motion.sufficient[1], 40.0f);
  EXPECT_FLOAT_EQ(motion.necessary[3], 3.0f);
  EXPECT_GE(static_cast<double>(RoundUp(0.1)), 0.1);
}

}  // namespace
}  // namespace foothold::pim
