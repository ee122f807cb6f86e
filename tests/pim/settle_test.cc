// Settling a reported pose onto the ground (settle.h): a state estimator's pose a fraction of a
// millimetre off the ground, a pose perturbed by centimetres and degrees, and the errors beyond
// the tolerance.
#include "core/pim/internal/settle.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/kinematics/kinematics.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/query.h"
#include "tests/pim/plan_checker.h"
#include "tests/pim/test_data.h"

namespace foothold::pim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class Settle : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadSkeleton5();
    flat_ = LoadGround("flat");
    prone_ = *NamedPose(model_, flat_, "prone");
  }
  PoseChecker Poses(double margin = 0.0) const {
    return PoseChecker(model_, flat_, model_.torque_limits(), margin);
  }
  Eigen::VectorXd Raised(double dz) const {
    Eigen::VectorXd q = prone_;
    q[1] += dz;
    return q;
  }
  robot::RobotModel model_;
  geometry::Surface flat_ = LoadGround("flat");
  Eigen::VectorXd prone_;
};

TEST_F(Settle, APoseThatRestsIsLeftAsItIs) {
  absl::StatusOr<Settled> s = SettleOnGround(Poses(), prone_, 0.02, "start");
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_TRUE(s->rests);
  EXPECT_EQ(s->q, prone_);
  EXPECT_EQ(s->max_move, 0.0);
}

TEST_F(Settle, AFractionOfAMillimetreAboveOrBelowSettles) {
  for (const double dz : {0.0002, -0.0003, 0.015, -0.01}) {
    absl::StatusOr<Settled> s = SettleOnGround(Poses(), Raised(dz), 0.02, "start");
    ASSERT_TRUE(s.ok()) << dz << ": " << s.status();
    ASSERT_TRUE(s->rests) << dz << ": " << s->reason;
    const PoseChecker poses = Poses();
    EXPECT_TRUE(poses.Feasible(s->q, s->state)) << dz;
    EXPECT_EQ(s->state, poses.Touching(s->q));
    // Nothing moves more than the pose was off (the ground is flat: a vertical move settles it).
    EXPECT_LE(s->max_move, std::abs(dz) + 1e-9) << dz;
    EXPECT_GE(s->max_move, std::abs(dz) - 1e-9) << dz;
    ASSERT_EQ(s->moves.size(), poses.points().names().size());
  }
}

TEST_F(Settle, BeyondTheToleranceIsAnErrorThatSaysByHowMuch) {
  absl::Status above = SettleOnGround(Poses(), Raised(0.035), 0.02, "start").status();
  EXPECT_EQ(above.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(above.message().find("0.015 m beyond the tolerance"), std::string_view::npos) << above;
  EXPECT_NE(above.message().find("start:"), std::string_view::npos) << above;
  absl::Status below = SettleOnGround(Poses(), Raised(-0.05), 0.02, "goal").status();
  EXPECT_EQ(below.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(below.message().find("below the ground"), std::string_view::npos) << below;
  EXPECT_NE(below.message().find("goal:"), std::string_view::npos) << below;
  // Tolerance 0: it must rest as given.
  EXPECT_EQ(SettleOnGround(Poses(), Raised(0.0002), 0.0, "start").status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST_F(Settle, BadTolerancesAndPosesAreRefusedNamingTheField) {
  for (const double t : {-0.01, 0.2, std::nan("")}) {
    absl::Status s = SettleOnGround(Poses(), prone_, t, "start").status();
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << t;
    EXPECT_NE(s.message().find("settle tolerance"), std::string_view::npos) << s;
  }
  Eigen::VectorXd nan = prone_;
  nan[4] = std::nan("");
  EXPECT_EQ(SettleOnGround(Poses(), nan, 0.02, "start").status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(SettleOnGround(Poses(), prone_.head(5), 0.02, "start").status().code(),
            absl::StatusCode::kInvalidArgument);
}

// The measurement: starts perturbed by up to 1 cm in height and 3 degrees per joint
// from each fallen pose. Three degrees at every joint of a body lying flat put its hand up to
// 10 cm into the ground or above it: at the default tolerance most such starts are refused
// (saying by how much), at the largest (0.1 m) most settle and plan. The README gives the
// shares (recovery_experiments --settle).
TEST_F(Settle, PerturbedStartsSettleAndPlanWithinTheirTolerance) {
  const World& world = SharedWorld("flat", 0.3, SelectParams{}.per_sample);
  const RecoveryPlanner planner(world.map, world.model, world.ground);
  int refused_deep = 0, refused_move = 0;
  for (const std::string name : {"prone", "curled"}) {
    std::mt19937 rng(10);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const Eigen::VectorXd fallen = *NamedPose(world.model, world.ground, name);
    int settled = 0, planned = 0;
    const int n = 20;
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd q = fallen;
      q[1] += 0.01 * unit(rng);
      for (int d = robot::kBaseDofs; d < q.size(); ++d) q[d] += 3.0 * kDeg * unit(rng);
      for (const double tolerance : {kDefaultSettleTolerance, kMaxSettleTolerance}) {
        QueryParams params;
        params.settle_tolerance = tolerance;
        absl::StatusOr<RecoveryPlan> plan =
            planner.Plan(q, std::nullopt, *StandingFor(world.model), params);
        if (!plan.ok()) {
          // Beyond the tolerance: an error saying by how much.
          EXPECT_EQ(plan.status().code(), absl::StatusCode::kInvalidArgument);
          refused_deep +=
              plan.status().message().find("below the ground") != std::string_view::npos;
          refused_move += plan.status().message().find("more than the settle tolerance") !=
                          std::string_view::npos;
          continue;
        }
        if (!plan->start_settle.rests) continue;
        EXPECT_LE(plan->start_settle.max_move, tolerance + 1e-9);
        if (tolerance < kMaxSettleTolerance) continue;
        ++settled;
        if (!plan->feasible) continue;
        ++planned;
        PlanClaims claims;
        claims.limits = world.map.info().build_limits;
        claims.margin = world.map.info().stability_margin;
        claims.standing = *StandingFor(world.model);
        ExpectValidPlan(*plan, world.model, world.ground, q, claims);
      }
    }
    std::cout << name << ": " << settled << " of " << n << " perturbed starts settle within 0.1 m, "
              << planned << " plan\n";
    EXPECT_GE(settled, n / 2) << name;
    EXPECT_GE(planned, settled / 2) << name;
  }
  EXPECT_GT(refused_deep, 0);
  EXPECT_GT(refused_move, 0);
}

}  // namespace
}  // namespace foothold::pim
