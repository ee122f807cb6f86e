// Plans for the replay tests: skeleton5 on a shipped ground, planned by the real planner.
#ifndef FOOTHOLD_TESTS_SIM_SIM_TEST_UTIL_H_
#define FOOTHOLD_TESTS_SIM_SIM_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/query.h"
#include "sim/replay.h"
#include "tests/pim/test_data.h"

namespace foothold::sim {

// `start` (a named pose) to standing on the shared map of `ground` at lattice `step`, under
// uniform `limit` Nm.
inline pim::RecoveryPlan PlanFrom(const pim::World& world, const std::string& start, double limit) {
  absl::StatusOr<Eigen::VectorXd> q = pim::NamedPose(world.model, world.ground, start);
  EXPECT_TRUE(q.ok()) << q.status();
  pim::QueryParams params;
  params.limits = Eigen::VectorXd::Constant(world.model.num_joints(), limit);
  absl::StatusOr<pim::RecoveryPlan> plan =
      pim::RecoveryPlanner(world.map, world.model, world.ground)
          .Plan(*q, std::nullopt, *pim::StandingFor(world.model), params);
  EXPECT_TRUE(plan.ok()) << plan.status();
  EXPECT_TRUE(plan->feasible) << plan->reason;
  return *std::move(plan);
}

inline void Print(const std::string& what, const pim::RecoveryPlan& plan, const ReplayReport& r,
                  const robot::RobotModel& model) {
  std::cout << what << ": " << plan.waypoints.size() << " waypoints, " << plan.contact_changes
            << " contact changes, length " << plan.length << " m\n  " << r.summary
            << "\n  peak torque";
  for (int j = 0; j < r.peak_torque.size(); ++j) {
    std::cout << " " << model.joints()[j].name << " " << r.peak_torque[j] << "/"
              << r.torque_limits[j];
  }
  std::cout << "\n  timestep " << r.timestep << " s (smallest joint inertia "
            << r.smallest_joint_inertia << " kg m^2)\n";
  for (const OffPlanContact& e : r.off_plan) {
    std::cout << "  off-plan " << OffPlanKindName(e.kind) << " " << e.name << " " << e.start << "-"
              << e.end << " s near waypoint " << e.waypoint << "\n";
  }
}

}  // namespace foothold::sim

#endif  // FOOTHOLD_TESTS_SIM_SIM_TEST_UTIL_H_
