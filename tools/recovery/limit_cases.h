// The torque limits around a start's uniform frontier under which recovery_experiments plans a
// named pose (and the MuJoCo guard replays those plans: tests/sim/curved_replay_test.cc).
#ifndef FOOTHOLD_TOOLS_RECOVERY_LIMIT_CASES_H_
#define FOOTHOLD_TOOLS_RECOVERY_LIMIT_CASES_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/pim/internal/query.h"

namespace foothold::pim {

struct LimitCase {
  std::string label;
  Eigen::VectorXd limits;
};

// The weakest elbow (joint 3) that still plans with the other joints at `limits` (bisection to
// 1 % of its limit there), and those limits with it.
inline Eigen::VectorXd WeakestElbow(const RecoveryPlanner& planner, const Eigen::VectorXd& start,
                                    const StandingGoal& standing, const QueryParams& base,
                                    Eigen::VectorXd limits) {
  auto plans = [&](const Eigen::VectorXd& probe) {
    QueryParams q = base;
    q.limits = probe;
    absl::StatusOr<RecoveryPlan> p = planner.Plan(start, std::nullopt, standing, q);
    return p.ok() && p->feasible;
  };
  double ok = limits[3], fails = 0.0;
  while (ok - fails > 0.01 * limits[3]) {
    Eigen::VectorXd probe = limits;
    probe[3] = 0.5 * (ok + fails);
    (plans(probe) ? ok : fails) = probe[3];
  }
  limits[3] = ok;
  return limits;
}

// Given the frontier's limits: the frontier, the frontier with the elbow at a quarter, the weakest
// elbow at the frontier and at `build`, and `build` with the elbow at a quarter. Each is expected
// to plan (the last two by construction, the others as the frontier says).
inline std::vector<LimitCase> LimitsAroundTheFrontier(const RecoveryPlanner& planner,
                                                      const Eigen::VectorXd& start,
                                                      const StandingGoal& standing,
                                                      const QueryParams& base,
                                                      const Eigen::VectorXd& build,
                                                      const Eigen::VectorXd& frontier) {
  auto nm = [](double v) { return std::to_string(v).substr(0, 5) + " Nm"; };
  std::vector<LimitCase> out = {{"at the frontier", frontier}};
  Eigen::VectorXd quarter = frontier;
  quarter[3] /= 4.0;
  out.push_back({"frontier, elbow at a quarter", quarter});
  const Eigen::VectorXd weakest = WeakestElbow(planner, start, standing, base, frontier);
  out.push_back({"frontier, weakest elbow " + nm(weakest[3]), weakest});
  const Eigen::VectorXd weakest_at_build = WeakestElbow(planner, start, standing, base, build);
  out.push_back({"100 Nm, weakest elbow " + nm(weakest_at_build[3]), weakest_at_build});
  Eigen::VectorXd elbow_quarter = build;
  elbow_quarter[3] /= 4.0;
  out.push_back({"100 Nm, elbow at 25 Nm", elbow_quarter});
  return out;
}

}  // namespace foothold::pim

#endif  // FOOTHOLD_TOOLS_RECOVERY_LIMIT_CASES_H_
