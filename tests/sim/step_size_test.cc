// The replay's step size rests on the smallest effective joint inertia over a plan: checked here
// against the dense mass matrix MuJoCo's full pipeline gives, inverted by Eigen.
#include "sim/step_size.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <limits>

#include "absl/strings/match.h"
#include "sim/mjcf.h"
#include "sim/mujoco_model.h"
#include "tests/sim/sim_test_util.h"

namespace foothold::sim {
namespace {

const pim::World& FlatMap() {
  return pim::SharedWorld("flat", 0.4, pim::SelectParams{}.per_sample);
}

MujocoModel Load(const pim::World& w) {
  absl::StatusOr<std::string> mjcf = MjcfFor(w.model, w.ground);
  EXPECT_TRUE(mjcf.ok()) << mjcf.status();
  absl::StatusOr<MujocoModel> sim = MujocoModel::FromMjcf(*mjcf);
  EXPECT_TRUE(sim.ok()) << sim.status();
  return *std::move(sim);
}

// The same number by another path: mj_forward, the dense M (mj_fullM), Eigen's inverse.
double DenseSmallestJointInertia(const mjModel* m, mjData* d,
                                 const std::vector<pim::Waypoint>& waypoints, int first_dof) {
  double smallest = std::numeric_limits<double>::infinity();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(m->nv, m->nv);
  for (const pim::Waypoint& w : waypoints) {
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = w.q[i];
    mj_forward(m, d);
    mj_fullM(m, M.data(), d->qM);
    const Eigen::MatrixXd inverse = M.inverse();
    for (int j = first_dof; j < m->nv; ++j) smallest = std::min(smallest, 1.0 / inverse(j, j));
  }
  return smallest;
}

TEST(StepSize, SmallestJointInertiaMatchesTheDenseMassMatrix) {
  const pim::World& w = FlatMap();
  const pim::RecoveryPlan plan = PlanFrom(w, "prone", 100.0);
  MujocoModel sim = Load(w);
  absl::StatusOr<double> fast = SmallestJointInertia(sim.model(), sim.data(), plan.waypoints,
                                                     robot::kBaseDofs, Termination());
  ASSERT_TRUE(fast.ok()) << fast.status();
  const double dense =
      DenseSmallestJointInertia(sim.model(), sim.data(), plan.waypoints, robot::kBaseDofs);
  EXPECT_GT(*fast, 0.0);
  EXPECT_NEAR(*fast, dense, 1e-9 * dense);
  // The light distal links set it (sim/step_size.h): skeleton5's elbow, a few 1e-3 kg m^2.
  EXPECT_LT(*fast, 0.02);
}

TEST(StepSize, ALongPlanStopsWhenItsTerminationFires) {
  const pim::World& w = FlatMap();
  const pim::RecoveryPlan plan = PlanFrom(w, "prone", 100.0);
  std::vector<pim::Waypoint> many;
  while (many.size() < 3000) many.insert(many.end(), plan.waypoints.begin(), plan.waypoints.end());
  MujocoModel sim = Load(w);
  const CancelFlag flag;
  flag.Cancel();
  absl::StatusOr<double> r = SmallestJointInertia(sim.model(), sim.data(), many, robot::kBaseDofs,
                                                  Termination().WithFlag(flag));
  EXPECT_EQ(r.status().code(), absl::StatusCode::kCancelled) << r.status();
  EXPECT_TRUE(absl::StartsWith(r.status().message(), "MuJoCo replay")) << r.status();
}

TEST(StepSize, TheStepIsHalvedUntilTheDamperIsStable) {
  EXPECT_DOUBLE_EQ(StableTimestep(1e-3, 10.0, 0.02), 1e-3);
  EXPECT_DOUBLE_EQ(StableTimestep(1e-3, 10.0, 0.005), 5e-4);
  EXPECT_DOUBLE_EQ(StableTimestep(1e-3, 10.0, 0.0), 1e-6) << "never below a microsecond";
}

}  // namespace
}  // namespace foothold::sim
