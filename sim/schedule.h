// A recovery plan in time: what the replay's controller tracks at each instant.
//
//  * [0, settle): waypoint 0 is held (the robot comes to rest on its contacts' soft springs).
//  * Then the plan, leg by leg. A leg is a run of waypoints in one contact state; it follows a
//    cycloidal time law, s(u) = L (u - sin(2 pi u) / (2 pi)), u = t / T, over the leg's length
//    L (the most-travelled designated point's path, summed waypoint to waypoint), T = L / speed:
//    the fastest point moves at `point_speed` on average and 2 x at the middle of the leg, and
//    velocity and acceleration are zero at both ends, so nothing is jerked at a contact change.
//    Targets are linear in s between waypoints (q, the velocity along it, and the plan's torques).
//  * Each contact change (consecutive waypoints in different states, at the same pose) is a
//    dwell of `dwell` seconds at that pose, the torque blended linearly in time from the one
//    waypoint's to the other's, so the load can move onto (or off) the contact.
//  * After the last waypoint, it is held for `hold` seconds.
// Angles that wrap (the base pitch, and joints without limits) are unwrapped along the plan: a
// plan may turn the pitch by 2 pi from one waypoint to the next (the same pose; measured on
// prone at the frontier), which interpolated as it stands would spin the robot once around.
#ifndef FOOTHOLD_SIM_SCHEDULE_H_
#define FOOTHOLD_SIM_SCHEDULE_H_

#include <Eigen/Core>
#include <vector>

#include "core/pim/contact_state.h"
#include "core/pim/recovery_query.h"
#include "core/robot/model.h"

namespace foothold::sim {

struct ScheduleOptions {
  double point_speed = 0.1;  // m/s, > 0
  double dwell = 0.5;        // s, >= 0
  double settle = 0.5;       // s, >= 0
  double hold = 2.0;         // s, >= 0
};

// What the plan asks for at one instant.
struct Target {
  Eigen::VectorXd q, qd;          // num_dofs
  Eigen::VectorXd torque;         // num_joints: the plan's, as feed-forward
  int waypoint = 0;               // the nearest waypoint in time
  pim::ContactState loaded = 0;   // contacts that carry load now (both states' during a dwell)
  pim::ContactState planned = 0;  // contacts of the state(s) in play (either state's in a dwell)
  bool holding = false;           // in the final hold
};

class Schedule {
 public:
  // Preconditions (Replay checks them): waypoints non-empty, sizes right, consecutive
  // waypoints in different states at the same pose, options in range.
  Schedule(const robot::RobotModel& model, const std::vector<pim::Waypoint>& waypoints,
           const ScheduleOptions& options);

  double plan_start() const { return options_.settle; }
  double plan_end() const { return plan_end_; }
  double end() const { return plan_end_ + options_.hold; }
  // When each waypoint is reached.
  const std::vector<double>& waypoint_times() const { return waypoint_times_; }

  // The targets at time t (clamped to [0, end()]); `out` is resized on first use only.
  void At(double t, Target& out) const;

 private:
  enum class Kind { kHold, kLeg, kDwell };
  struct Piece {
    Kind kind = Kind::kHold;
    double start = 0.0, duration = 0.0;
    int first = 0, last = 0;  // waypoints: a leg's range, a dwell's pair, a hold's one
  };
  void AddLeg(int first, int last);
  void LegAt(const Piece& p, double tau, Target& out) const;
  void Fill(int waypoint, Target& out) const;

  const std::vector<pim::Waypoint>* waypoints_;
  std::vector<Eigen::VectorXd> q_;  // the waypoints' q, unwrapped
  ScheduleOptions options_;
  std::vector<double> travel_;  // cumulative, along the waypoints (it does not grow in a dwell)
  std::vector<Piece> pieces_;
  std::vector<double> waypoint_times_;
  double plan_end_ = 0.0;
};

// The most any designated point moves between consecutive waypoints, cumulated (size = waypoints).
std::vector<double> CumulativeTravel(const robot::RobotModel& model,
                                     const std::vector<pim::Waypoint>& waypoints);

}  // namespace foothold::sim

#endif  // FOOTHOLD_SIM_SCHEDULE_H_
