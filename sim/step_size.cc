#include "sim/step_size.h"

#include <algorithm>
#include <limits>

namespace foothold::sim {

absl::StatusOr<double> SmallestJointInertia(const mjModel* m, mjData* d,
                                            const std::vector<pim::Waypoint>& waypoints,
                                            int first_dof, const Termination& stop) {
  // Polled every so many waypoints: one costs a few microseconds.
  constexpr std::size_t kPollEvery = 256;
  double smallest = std::numeric_limits<double>::infinity();
  std::vector<mjtNum> unit(m->nv), column(m->nv);
  for (std::size_t w = 0; w < waypoints.size(); ++w) {
    if ((w + 1) % kPollEvery == 0 && stop.ShouldStop()) return stop.Status("MuJoCo replay");
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = waypoints[w].q[i];
    // Only the mass matrix and its factor: collisions and constraints (most of mj_forward,
    // which this used to call) do not change M.
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);
    mj_factorM(m, d);
    for (int j = first_dof; j < m->nv; ++j) {
      std::fill(unit.begin(), unit.end(), 0.0);
      unit[j] = 1.0;
      mj_solveM(m, d, column.data(), unit.data(), 1);
      smallest = std::min(smallest, 1.0 / column[j]);
    }
  }
  return smallest;
}

double StableTimestep(double timestep, double kd, double inertia) {
  constexpr double kShortest = 1e-6;  // s
  double dt = timestep;
  while (dt > kShortest && kd * dt > inertia) dt *= 0.5;
  return std::max(dt, kShortest);
}

}  // namespace foothold::sim
