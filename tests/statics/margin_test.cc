// Stability margins checked against independent math: on the feet alone the margin is the
// centre of mass's distance to the ends of the heel-toe support; in general the LP's largest
// displacement agrees with bisection on displaced equilibria; and both ends imply every
// displacement in between (the convexity the margin check relies on).
#include "core/statics/margin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>

#include "core/kinematics/kinematics.h"
#include "core/robot/skeleton5.h"

namespace foothold::statics {
namespace {

namespace s5 = robot::skeleton5;
constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

robot::RobotModel Skeleton() {
  auto m = s5::Load(FOOTHOLD_DEPLOY_DIR);
  EXPECT_TRUE(m.ok()) << m.status();
  return *m;
}

std::vector<ActiveContact> Flat(std::vector<int> ids, double mu = 0.6) {
  std::vector<ActiveContact> out;
  for (int id : ids) out.push_back({id, Vec2::UnitY(), mu, 0});
  return out;
}

// Upright on heel and toe (heel at the origin, the sole along +x), legs straight, the upper
// body and arms anywhere: the centre of mass moves over (and beyond) the foot.
Eigen::VectorXd Standing(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> hip(-0.4, 0.2), shoulder(-0.5, 2.5), elbow(0.0, 2.0);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[4] = hip(rng);
  q[5] = shoulder(rng);
  q[6] = elbow(rng);
  return q;
}

TEST(Margin, OnTheFeetItIsTheCentreOfMassDistanceToTheSupportEnds) {
  const robot::RobotModel model = Skeleton();
  const Eigen::VectorXd unlimited = Eigen::VectorXd::Constant(4, kInf);
  std::mt19937_64 rng(3);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::VectorXd q = Standing(rng);
    const kinematics::Kinematics k(model, q);
    const StaticsProblem problem(k, Flat({s5::kHeel, s5::kToe}));
    const double com = k.CenterOfMass().x();
    const double heel = k.ContactPosition(s5::kHeel).x(), toe = k.ContactPosition(s5::kToe).x();
    const std::optional<double> margin = LargestMargin(problem, unlimited, 1.0);
    if (com < heel - 1e-12 || com > toe + 1e-12) {
      EXPECT_FALSE(margin.has_value()) << "centre of mass outside the foot at " << com;
      ++outside;
      continue;
    }
    ASSERT_TRUE(margin.has_value()) << "centre of mass at " << com;
    EXPECT_NEAR(*margin, std::min(com - heel, toe - com), 1e-9);
    ++inside;
  }
  EXPECT_GT(inside, 30);
  EXPECT_GT(outside, 30);
}

TEST(Margin, TheLargestShiftAgreesWithBisectionOnDisplacedEquilibria) {
  const robot::RobotModel model = Skeleton();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // Lying on the front on flat ground with the torso propped on the hand: several contacts,
    // torques that matter, limits from generous to tight.
    Eigen::VectorXd q(7);
    q << 0, 0.05 + 0.1 * std::abs(u(rng)), -kPi / 2 + 0.4 * u(rng), 1.2 + u(rng),
        -0.5 + 0.5 * u(rng), 2.0 + 0.8 * u(rng), 0.5 + 0.5 * u(rng);
    const kinematics::Kinematics k(model, q);
    // Whatever the pose, use the contacts it would rest on if they were on the ground: the test
    // is about the LP, so the contacts carry upward normals wherever they are.
    const StaticsProblem problem(k, Flat({s5::kToe, s5::kKneeContact, s5::kHandContact}));
    const Eigen::VectorXd limits = Eigen::VectorXd::Constant(4, 20.0 + 60.0 * std::abs(u(rng)));
    for (int sign : {+1, -1}) {
      if (!problem.FeasibleUnderLimits(limits)) {
        // The margin of a pose that does not balance as it is does not exist, even when it
        // would balance displaced.
        EXPECT_FALSE(LargestMargin(problem, limits, 0.5).has_value());
        continue;
      }
      const std::optional<double> shift = problem.LargestComShift(sign, limits, 0.5);
      ASSERT_TRUE(shift.has_value()) << "trial " << trial;
      // Bisection on "the displaced problem has an equilibrium within the limits".
      double lo = 0.0, hi = 0.5;
      if (problem.WithComShift(sign * hi).FeasibleUnderLimits(limits)) {
        EXPECT_NEAR(*shift, 0.5, 1e-9);
        continue;
      }
      for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + hi);
        (problem.WithComShift(sign * mid).FeasibleUnderLimits(limits) ? lo : hi) = mid;
      }
      EXPECT_NEAR(*shift, lo, 1e-6) << "trial " << trial << " sign " << sign;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(Margin, BothEndsHoldingMeansEveryDisplacementBetweenHolds) {
  const robot::RobotModel model = Skeleton();
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> frac(-1.0, 1.0);
  int held = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = Standing(rng);
    const kinematics::Kinematics k(model, q);
    const StaticsProblem problem(k, Flat({s5::kHeel, s5::kToe}));
    const Eigen::VectorXd limits = Eigen::VectorXd::Constant(4, 40.0);
    const double m = 0.02;
    bool ends = true;
    for (const StaticsProblem& end : MarginEnds(problem, m))
      ends = ends && end.FeasibleUnderLimits(limits);
    if (!ends) continue;
    ++held;
    for (int i = 0; i < 10; ++i) {
      EXPECT_TRUE(problem.WithComShift(m * frac(rng)).FeasibleUnderLimits(limits))
          << "trial " << trial;
    }
  }
  EXPECT_GT(held, 20);
  EXPECT_EQ(
      MarginEnds(StaticsProblem(kinematics::Kinematics(model, Eigen::VectorXd::Zero(7)), Flat({0})),
                 0.0)
          .size(),
      1u);
}

}  // namespace
}  // namespace foothold::statics
