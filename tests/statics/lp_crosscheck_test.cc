// The dense simplex against Clp on random statics LPs of skeleton5: random poses, contact sets,
// normals, friction, slides and torque limits (including unlimited and zero).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "core/robot/skeleton5.h"
#include "core/statics/equilibrium.h"
#include "core/statics/lp.h"

namespace foothold::statics {
namespace {

TEST(LpCrossCheck, DenseSimplexAgreesWithClpOnTenThousandStaticsProblems) {
  auto model = robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR);
  ASSERT_TRUE(model.ok()) << model.status();
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double pi = std::numbers::pi;
  int feasible = 0, infeasible = 0, torque_limited = 0;
  int refined_lower = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    Eigen::VectorXd q(7);
    q << u(rng) - 0.5, u(rng) - 0.5, (2 * u(rng) - 1) * pi, 0, 0, 0, 0;
    for (int j = 0; j < 4; ++j) {
      const auto& joint = model->joints()[j];
      q[3 + j] = joint.lower + u(rng) * (joint.upper - joint.lower);
    }
    kinematics::Kinematics k(*model, q);
    std::vector<ActiveContact> contacts;
    for (int c = 0; c < model->num_contacts(); ++c) {
      if (u(rng) < 0.4) {
        const double a = (u(rng) - 0.5) * 2.4;  // normals within about 70 deg of up
        ActiveContact ac{c, Vec2(-std::sin(a), std::cos(a)), u(rng) < 0.1 ? 0.0 : 1.2 * u(rng), 0};
        if (u(rng) < 0.15) ac.slide = u(rng) < 0.5 ? 1 : -1;
        contacts.push_back(ac);
      }
    }
    if (contacts.empty()) contacts.push_back({0, Vec2::UnitY(), 0.6, 0});
    Eigen::VectorXd limits(4);
    for (int j = 0; j < 4; ++j) {
      const double r = u(rng);
      limits[j] = r < 0.05  ? 0.0
                  : r < 0.1 ? std::numeric_limits<double>::infinity()
                            : 1 + 150 * u(rng);
    }
    StaticsProblem p(k, contacts);
    const auto dense = p.Solve(limits, {LpBackend::kDenseSimplex, false, false});
    const auto clp = p.Solve(limits, {LpBackend::kClp, false, false});
    const bool dense_balanced = std::isfinite(dense.max_torque_ratio);
    const bool clp_balanced = std::isfinite(clp.max_torque_ratio);
    ASSERT_EQ(dense_balanced, clp_balanced) << "trial " << trial;
    if (!dense_balanced) {
      ++infeasible;
      continue;
    }
    // Same optimum (the optimal forces may differ when the optimum is not unique).
    ASSERT_NEAR(dense.max_torque_ratio, clp.max_torque_ratio,
                1e-7 * std::max(1.0, clp.max_torque_ratio))
        << "trial " << trial;
    ++(dense.feasible ? feasible : torque_limited);
    // Refined (min sum of ratios at the min worst ratio): same worst ratio, no larger sum, and
    // the same sum from both solvers.
    const auto fine = p.Solve(limits, {LpBackend::kDenseSimplex, false, true});
    const auto fine_clp = p.Solve(limits, {LpBackend::kClp, false, true});
    auto ratio_sum = [&](const EquilibriumResult& r) {
      double sum = 0.0;
      for (int j = 0; j < 4; ++j) {
        if (limits[j] > 0.0 && std::isfinite(limits[j])) sum += r.required_torque[j] / limits[j];
      }
      return sum;
    };
    ASSERT_EQ(fine.feasible, dense.feasible) << "trial " << trial;
    ASSERT_NEAR(fine.max_torque_ratio, dense.max_torque_ratio,
                1e-7 * std::max(1.0, dense.max_torque_ratio));
    ASSERT_LE(ratio_sum(fine), ratio_sum(dense) + 1e-7);
    refined_lower += ratio_sum(fine) < ratio_sum(dense) - 1e-6;
    ASSERT_NEAR(ratio_sum(fine), ratio_sum(fine_clp), 1e-6 * std::max(1.0, ratio_sum(fine_clp)))
        << "trial " << trial;
    // Both dense solutions really balance the robot with every force in its cone.
    for (const EquilibriumResult* r : {&dense, &fine}) {
      Eigen::VectorXd wrench = k.GravityVector();
      for (size_t i = 0; i < contacts.size(); ++i) {
        const Vec2& f = r->forces[i];
        const Vec2 n = contacts[i].normal.normalized(), t(n.y(), -n.x());
        const double fn = f.dot(n), ft = f.dot(t);
        ASSERT_GE(fn, -1e-7);
        ASSERT_LE(std::abs(ft), contacts[i].friction * fn + 1e-7);
        if (contacts[i].slide != 0) {
          ASSERT_NEAR(ft, -contacts[i].slide * contacts[i].friction * fn, 1e-7);
        }
        wrench -= k.ContactJacobian(contacts[i].contact).transpose() * f;
      }
      ASSERT_LT(wrench.head(3).norm(), 1e-6) << "trial " << trial;
      ASSERT_LT((wrench.tail(4) - r->torque).norm(), 1e-6);
    }
  }
  // The sample must exercise every outcome.
  EXPECT_GT(feasible, 300);
  EXPECT_GT(infeasible, 300);
  EXPECT_GT(torque_limited, 200);
  std::printf("feasible %d, torque-limited %d, no balance %d; refinement lowered the sum in %d\n",
              feasible, torque_limited, infeasible, refined_lower);
}

}  // namespace
}  // namespace foothold::statics

namespace foothold::statics {
namespace {

TEST(LpCrossCheck, DenseSimplexAgreesWithClpOnRandomSmallLps) {
  // Generic LPs (not statics): random dense equality and inequality rows, some with negative
  // right-hand sides, degenerate zeros, and objectives of either sign. A last row bounds the sum
  // of x: Clp 1.17 reports some unbounded LPs as primal infeasible, and statics LPs are always
  // bounded (min r, r >= 0), so the comparison is on infeasible versus optimal.
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int counts[3] = {0, 0, 0};
  for (int trial = 0; trial < 5000; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 8), me = static_cast<int>(rng() % 3),
              mu = static_cast<int>(rng() % 8);
    DenseLp lp;
    lp.c = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); });
    lp.a_eq = Eigen::MatrixXd::NullaryExpr(me, n, [&] { return u(rng) < -0.6 ? 0.0 : u(rng); });
    lp.b_eq = Eigen::VectorXd::NullaryExpr(me, [&] { return u(rng) < -0.5 ? 0.0 : u(rng); });
    lp.a_ub = Eigen::MatrixXd::NullaryExpr(mu, n, [&] { return u(rng) < -0.6 ? 0.0 : u(rng); });
    lp.b_ub = Eigen::VectorXd::NullaryExpr(mu + 1, [&] { return u(rng) < -0.5 ? 0.0 : u(rng); });
    lp.a_ub.conservativeResize(mu + 1, n);
    lp.a_ub.row(mu).setOnes();
    lp.b_ub[mu] = 10.0;
    const LpSolution d = SolveLpDense(lp), c = SolveLpClp(lp);
    ASSERT_NE(d.status, LpStatus::kFailed) << "trial " << trial;
    ASSERT_EQ(d.status, c.status) << "trial " << trial;
    ++counts[static_cast<int>(d.status)];
    if (d.status != LpStatus::kOptimal) continue;
    ASSERT_NEAR(d.objective, c.objective, 1e-7 * std::max(1.0, std::abs(c.objective)))
        << "trial " << trial;
    ASSERT_GE(d.x.minCoeff(), 0.0);
    if (me > 0) {
      ASSERT_LT((lp.a_eq * d.x - lp.b_eq).cwiseAbs().maxCoeff(), 1e-8);
    }
    ASSERT_LT((lp.a_ub * d.x - lp.b_ub).maxCoeff(), 1e-8);
  }
  EXPECT_GT(counts[static_cast<int>(LpStatus::kOptimal)], 500);
  EXPECT_GT(counts[static_cast<int>(LpStatus::kInfeasible)], 200);
}

TEST(LpCrossCheck, DenseSimplexReportsUnboundedAndInfeasible) {
  DenseLp lp;  // min -x0 - x1  s.t.  x0 - x1 <= 1: unbounded along x0 = x1
  lp.c = Eigen::Vector2d(-1, -1);
  lp.a_eq.resize(0, 2);
  lp.b_eq.resize(0);
  lp.a_ub = Eigen::RowVector2d(1, -1);
  lp.b_ub = Eigen::VectorXd::Constant(1, 1.0);
  EXPECT_EQ(SolveLpDense(lp).status, LpStatus::kUnbounded);
  lp.c = Eigen::Vector2d(1, 1);
  lp.a_eq = Eigen::RowVector2d(1, 1);
  lp.b_eq = Eigen::VectorXd::Constant(1, -1.0);  // x0 + x1 = -1 with x >= 0
  EXPECT_EQ(SolveLpDense(lp).status, LpStatus::kInfeasible);
  EXPECT_EQ(SolveLpClp(lp).status, LpStatus::kInfeasible);
}

}  // namespace
}  // namespace foothold::statics
