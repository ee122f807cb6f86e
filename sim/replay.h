// Replay of a recovery plan in MuJoCo: does the plan work under real contact dynamics?
//
// The robot and ground become MJCF (sim/mjcf.h); the robot starts at rest in the plan's first
// waypoint, its points on the ground; the plan is played in time (sim/schedule.h) and tracked
// by a joint-space PD controller with the plan's own torques as feed-forward,
//     tau_j = clip(tau_plan_j + kp (q*_j - q_j) + kd (qd*_j - qd_j), +-torque_limits_j),
// at every step of the simulation; nothing else acts on the robot (the base is free). After the
// last waypoint the final targets are held for `hold` seconds.
//
// Choices, measured on skeleton5 (tests/sim/replay_test.cc, README "Replay in MuJoCo"):
//  * speed: the fastest designated point moves at 0.1 m/s on average (0.2 m/s at the middle of
//    a leg, at rest at every contact change), a 0.5 s dwell at each contact change, 0.5 s of
//    settling at the start. At 0.05, 0.1, 0.2 and 0.4 m/s the prone plan does the same thing;
//    the joint torques rise with speed above the plan's (the knee's peak: 27, 37, 54, 100 Nm
//    against 22 planned; at 0.1 m/s the knee's excess is a stick-slip chatter of the sliding
//    hand).
//  * gains: kp = 300 Nm/rad, kd = 10 Nm s/rad on every joint (1 degree of error is 5 Nm; from
//    150/5 to 1000/30 the outcome is the same, the stick-slip torques grow with the gains).
//  * step: 1 ms or shorter, as sim/step_size.h needs for the explicit damping (0.25 ms for
//    skeleton5); 0.1 and 0.05 ms change the peak torques by under 1 %.
//  * contacts: MuJoCo's defaults (soft, about 0.5 mm deep under the robot's weight), elliptic
//    Coulomb cones with the surface's friction, 5 mm spheres (sim/mjcf.h).
// The report is what happened: a plan that falls or slips is reported as such, never retried
// with other gains.
//
// Thread-safe: every call has its own model and data; MuJoCo's process-wide handlers are
// routed per thread (sim/mujoco_guard.h). The CPU time reported is this thread's.
#ifndef FOOTHOLD_SIM_REPLAY_H_
#define FOOTHOLD_SIM_REPLAY_H_

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/common/termination.h"
#include "core/geometry/surface.h"
#include "core/pim/recovery_query.h"
#include "core/robot/model.h"
#include "sim/contact_watch.h"
#include "sim/mjcf.h"
#include "sim/schedule.h"

namespace foothold::sim {

struct ReplayOptions {
  MjcfOptions mjcf;  // its torque_limits are ignored: Replay's are used
  ScheduleOptions schedule;
  double kp = 300.0;            // Nm/rad, >= 0
  double kd = 10.0;             // Nm s/rad, >= 0
  double sample_rate = 30.0;    // Hz, > 0: the reported trajectory
  double contact_slack = 0.01;  // m, >= 0 (sim/contact_watch.h)
  double merge_gap = 0.05;      // s, >= 0 (sim/contact_watch.h)
  // m, > 0: the replay stops once the centre of mass is this much higher or lower than planned:
  // the robot has fallen (or never rose), and the rest would only add CPU time. The centre of
  // mass, not a point, so that an arm that drops is not a fall; its height, not its place, so
  // that a robot that slides along the ground is played to the end. Infinity: never.
  double abort_com_height_deviation = 0.2;
  // Polled every 16 engine steps (and every 256 waypoints while the step is chosen); once it
  // says stop the replay ends with its status (the caller's deadline or cancellation). Default:
  // never stops.
  Termination stop;
};

struct Deviation {
  double distance = 0.0;  // m, between the simulated and the planned place
  std::string point;      // as kinematics::NamedPoints names it
  double time = 0.0;      // s, simulated
  int waypoint = 0;       // nearest in time
};

struct TrajectorySample {
  double time = 0.0;
  Eigen::VectorXd q;          // simulated
  Eigen::VectorXd planned_q;  // the schedule's target at that time
};

struct ReplayReport {
  // Standing (pim::UprightAndHigh, and the ground touched by some of the feet and nothing else)
  // at the end, and at every step of the final hold.
  bool ends_standing = false;
  bool stays_standing = false;
  std::optional<double> first_not_standing;  // s: the first step of the hold that was not
  bool aborted = false;                      // stopped at abort_com_height_deviation:
  Deviation fall;                            // "centre of mass", its height gap (m, signed), when
  Deviation worst;                           // over the whole replay, settling included
  Deviation worst_in_plan;                   // up to plan_end (a fall in the hold left out)
  Eigen::VectorXd peak_torque;               // per joint, max |applied|, Nm
  Eigen::VectorXd peak_torque_in_plan;       // the same up to plan_end
  Eigen::VectorXd torque_limits;             // per joint, as given
  std::vector<OffPlanContact> off_plan;      // in order of start
  std::vector<double> waypoint_times;        // s, when the schedule reaches each waypoint
  std::vector<TrajectorySample> samples;     // at sample_rate, from t = 0
  double plan_start = 0.0, plan_end = 0.0;   // s: the plan's part of the replay
  double timestep = 0.0;                     // s, the integration step used (sim/step_size.h)
  double smallest_joint_inertia = 0.0;       // kg m^2, that chose it
  double simulated_seconds = 0.0;
  double cpu_seconds = 0.0;  // this thread's
  std::string summary;       // one line
};

// Replays `waypoints` (a plan of `model` on `ground`) under `torque_limits` (per joint, Nm, the
// query's) and judges the end by `standing`. Errors: InvalidArgument naming the field for bad
// input (empty plan, sizes, NaN, negative limits, a ground that is not one profile, a contact
// change while moving, a first pose below the ground, options out of range); Internal when the
// engine fails (MuJoCo's message, or its numbers blew up), which is not a verdict on the plan.
absl::StatusOr<ReplayReport> Replay(const robot::RobotModel& model, const geometry::Surface& ground,
                                    const std::vector<pim::Waypoint>& waypoints,
                                    const Eigen::VectorXd& torque_limits,
                                    const pim::StandingGoal& standing,
                                    const ReplayOptions& options = {});

}  // namespace foothold::sim

#endif  // FOOTHOLD_SIM_REPLAY_H_
