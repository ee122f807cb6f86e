#include "sim/step_size.h"

#include <algorithm>
#include <limits>

namespace foothold::sim {

double SmallestJointInertia(const mjModel* m, mjData* d,
                            const std::vector<pim::Waypoint>& waypoints, int first_dof) {
  double smallest = std::numeric_limits<double>::infinity();
  std::vector<mjtNum> unit(m->nv), column(m->nv);
  for (const pim::Waypoint& w : waypoints) {
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = w.q[i];
    mj_forward(m, d);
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
