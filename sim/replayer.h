// The replay loop behind sim::Replay (sim/replay.h): controller, observation, report. One
// Replayer per replay, on one thread; its MuJoCo calls must run inside RunGuarded.
#ifndef FOOTHOLD_SIM_REPLAYER_H_
#define FOOTHOLD_SIM_REPLAYER_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "core/geometry/surface.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/named_points.h"
#include "core/pim/recovery_query.h"
#include "core/robot/model.h"
#include "sim/contact_watch.h"
#include "sim/mujoco_model.h"
#include "sim/replay.h"
#include "sim/schedule.h"

namespace foothold::sim {

class Replayer {
 public:
  // Every argument must outlive the Replayer; the input is checked (CheckReplayInput) and `sim`
  // is MjcfFor(model, ground) loaded.
  Replayer(const robot::RobotModel& model, const geometry::Surface& ground,
           const std::vector<pim::Waypoint>& waypoints, const Eigen::VectorXd& torque_limits,
           const pim::StandingGoal& standing, const ReplayOptions& options, MujocoModel& sim);

  // Finds the model's elements by name; Internal if the MJCF is not the one MjcfFor writes.
  absl::Status Bind();
  // Plays the schedule to its end or to the abort, at the step sim/step_size.h chooses.
  // Internal when the engine's numbers fail.
  absl::Status Run();
  // The report (CPU time and summary are the caller's).
  ReplayReport& report() { return report_; }

 private:
  struct Touch {
    pim::ContactState points = 0;  // designated contacts touching the ground
    std::uint64_t links = 0;       // links whose capsules touch it
  };
  absl::Status Start();
  void Control(const Target& target);
  Touch Touching() const;
  absl::Status CheckEngine(double t, int waypoint) const;
  void Observe(double t, const Eigen::VectorXd& q, const Target& target, bool stepped, bool sample);
  void ObserveDeviation(double t, const Eigen::VectorXd& q, const Target& target);
  void ObserveFall(double t, int waypoint);
  void ObserveStanding(double t, const Eigen::VectorXd& q, const Touch& touch);

  const robot::RobotModel& model_;
  const geometry::Surface& ground_;
  const std::vector<pim::Waypoint>& waypoints_;
  const Eigen::VectorXd& limits_;
  const pim::StandingGoal& standing_;
  const ReplayOptions& options_;
  mjModel* m_;
  mjData* d_;
  Schedule schedule_;
  kinematics::NamedPoints points_;
  kinematics::Kinematics simulated_, planned_;
  ContactWatch watch_;
  std::vector<int> actuator_;      // per joint
  std::vector<int> geom_contact_;  // per geom: the designated contact it is, or -1
  std::vector<int> geom_link_;     // per geom: the link whose capsule it is, or -1
  std::vector<bool> geom_ground_;  // per geom
  ReplayReport report_;
  bool holding_seen_ = false;
};

}  // namespace foothold::sim

#endif  // FOOTHOLD_SIM_REPLAYER_H_
