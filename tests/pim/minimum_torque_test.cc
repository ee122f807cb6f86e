// StaticsProblem::MinimumTorque checked against bisection on FeasibleUnderLimits, which it must
// agree with by definition, on random skeleton5 poses on flat ground.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/kinematics/kinematics.h"
#include "core/robot/skeleton5.h"
#include "core/statics/equilibrium.h"

namespace foothold::statics {
namespace {

TEST(MinimumTorque, AgreesWithBisectionOnFeasibility) {
  absl::StatusOr<robot::RobotModel> model = robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR);
  ASSERT_TRUE(model.ok()) << model.status();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::VectorXd lo = model->lower_bounds(), hi = model->upper_bounds();
  int compared = 0;
  for (int trial = 0; trial < 400 && compared < 150; ++trial) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model->num_dofs());
    q[2] = (unit(rng) - 0.5) * 3.0;
    for (int j = 0; j < model->num_joints(); ++j) {
      const int d = robot::kBaseDofs + j;
      q[d] = lo[d] + unit(rng) * (hi[d] - lo[d]);
    }
    kinematics::Kinematics k(*model, q);
    // Support on every designated point that is lowest, plus a random second one: the LP is
    // what is tested, not whether the pose is physical.
    std::vector<ActiveContact> contacts;
    for (int c : {0, 1 + static_cast<int>(unit(rng) * 6)}) {
      ActiveContact a;
      a.contact = c;
      a.normal = Vec2(0, 1);
      a.friction = 0.6;
      contacts.push_back(a);
    }
    const StaticsProblem problem(k, contacts);
    const int joint = static_cast<int>(unit(rng) * model->num_joints());
    Eigen::VectorXd limits =
        Eigen::VectorXd::Constant(model->num_joints(), 10.0 + 90.0 * unit(rng));
    const double need = problem.MinimumTorque(joint, limits);
    const double need_clp = problem.MinimumTorque(joint, limits, LpBackend::kClp);
    if (std::isinf(need)) {
      EXPECT_TRUE(std::isinf(need_clp));
      limits[joint] = 1e9;
      EXPECT_FALSE(problem.FeasibleUnderLimits(limits));
      continue;
    }
    EXPECT_NEAR(need, need_clp, 1e-6 * (1.0 + need));
    limits[joint] = need * (1.0 + 1e-6) + 1e-9;
    EXPECT_TRUE(problem.FeasibleUnderLimits(limits)) << "trial " << trial;
    if (need > 1e-3) {
      limits[joint] = need * (1.0 - 1e-4);
      EXPECT_FALSE(problem.FeasibleUnderLimits(limits)) << "trial " << trial;
    }
    ++compared;
  }
  EXPECT_GE(compared, 100);
}

}  // namespace
}  // namespace foothold::statics
