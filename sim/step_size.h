// The integration step the replay needs. The PD damping is explicit (it is part of the torque that
// is clipped to the limits, so it cannot be handed to MuJoCo's implicit joint damping), and an
// explicit damper kd on an inertia I is stable only while kd * dt < 2 I. The light distal links
// make I small: skeleton5's elbow, with the forearm folded, moves an effective 0.005 kg m^2, so
// kd = 10 Nm s/rad at 1 ms sits at the bound, and the free arm was measured to oscillate and
// blow up there. So the step is halved until kd * dt <= I for the smallest effective joint
// inertia, 1 / (M^-1)_jj, over the plan's waypoints: half the bound.
#ifndef FOOTHOLD_SIM_STEP_SIZE_H_
#define FOOTHOLD_SIM_STEP_SIZE_H_

#include <mujoco/mujoco.h>

#include <vector>

#include "absl/status/statusor.h"
#include "core/common/termination.h"
#include "core/pim/recovery_query.h"

namespace foothold::sim {

// The smallest 1 / (M^-1)_jj over the joints (dofs from `first_dof` on) and the waypoints' q.
// Overwrites d's state. A plan densified to 1 mm has thousands of waypoints, so `stop` is
// polled as it goes: its status when it fires.
absl::StatusOr<double> SmallestJointInertia(const mjModel* m, mjData* d,
                                            const std::vector<pim::Waypoint>& waypoints,
                                            int first_dof, const Termination& stop);

// `timestep` halved until kd * dt <= inertia (at least 1e-6 s).
double StableTimestep(double timestep, double kd, double inertia);

}  // namespace foothold::sim

#endif  // FOOTHOLD_SIM_STEP_SIZE_H_
