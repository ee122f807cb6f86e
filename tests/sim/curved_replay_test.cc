// Plans on the curved ground (deploy/surfaces/curved.json), replayed in MuJoCo: the guard that a
// change to the map keeps its plans executable, not only statically feasible. On 2026-12-22 a
// build that joined transition vertices to more posture partners (docs/recovery.md, "Bumps")
// kept every static rate and made 4 of these 6 prone plans fall or end short of standing; no
// other test noticed.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "core/pim/internal/frontier.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/pseudo_inverse.h"
#include "core/pim/internal/query.h"
#include "sim/replay.h"
#include "tests/pim/test_data.h"
#include "tools/recovery/limit_cases.h"

namespace foothold::sim {
namespace {

// recovery_experiments --replay's queries for one named pose: the build limits, then those
// around the uniform frontier (tools/recovery/limit_cases.h).
std::vector<pim::LimitCase> Queries(const pim::RecoveryPlanner& planner,
                                    const Eigen::VectorXd& start,
                                    const pim::StandingGoal& standing) {
  const Eigen::VectorXd build = Eigen::VectorXd::Constant(4, 100.0);
  std::vector<pim::LimitCase> out = {{"build limits", build}};
  absl::StatusOr<pim::UniformFrontier> frontier =
      pim::FindUniformFrontier(planner, build, start, std::nullopt, standing, {});
  EXPECT_TRUE(frontier.ok() && frontier->exists);
  if (!frontier.ok() || !frontier->exists) return out;
  for (pim::LimitCase& c :
       pim::LimitsAroundTheFrontier(planner, start, standing, {}, build, frontier->limits)) {
    out.push_back(std::move(c));
  }
  return out;
}

// Prone and curled, each under those six limits: every plan ends standing and stays standing
// through MuJoCo's 2 s hold. Measured: 12 of 12 (the frontier 34.38 Nm for prone), on the
// step-0.3 map with the 0.02 m margin (about 160 s to build on two threads).
TEST(CurvedReplay, ProneAndCurledStandUnderEveryLimitTheExperimentsTry) {
  const pim::World& world = pim::SharedWorld("curved", 0.3, pim::SelectParams{}.per_sample);
  const pim::StandingGoal standing = *pim::StandingFor(world.model);
  const pim::RecoveryPlanner planner(world.map, world.model, world.ground);
  int replays = 0;
  for (const std::string pose : {"prone", "curled"}) {
    const absl::StatusOr<Eigen::VectorXd> start = pim::NamedPose(world.model, world.ground, pose);
    ASSERT_TRUE(start.ok()) << start.status();
    for (const auto& [label, limits] : Queries(planner, *start, standing)) {
      pim::QueryParams q;
      q.limits = limits;
      absl::StatusOr<pim::RecoveryPlan> plan = planner.Plan(*start, std::nullopt, standing, q);
      ASSERT_TRUE(plan.ok()) << plan.status();
      ASSERT_TRUE(plan->feasible) << pose << ", " << label << ": " << plan->reason;
      absl::StatusOr<ReplayReport> r =
          Replay(world.model, world.ground, plan->waypoints, limits, standing);
      ASSERT_TRUE(r.ok()) << r.status();
      std::cout << pose << ", " << label << " (" << plan->waypoints.size()
                << " waypoints): " << r->summary << "\n";
      EXPECT_TRUE(r->ends_standing && r->stays_standing) << pose << ", " << label << ": "
                                                         << r->summary;
      ++replays;
    }
  }
  EXPECT_EQ(replays, 12);
}

}  // namespace
}  // namespace foothold::sim
