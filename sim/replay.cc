#include "sim/replay.h"

#include <time.h>

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "sim/mujoco_guard.h"
#include "sim/mujoco_model.h"
#include "sim/replay_input.h"
#include "sim/replayer.h"

namespace foothold::sim {
namespace {

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string Verdict(const ReplayReport& r) {
  if (r.aborted) {
    return absl::StrFormat(
        "fell: the %s %.2f m %s than planned at t = %.2f s (near waypoint %d), replay stopped",
        r.fall.point, std::abs(r.fall.distance), r.fall.distance < 0 ? "lower" : "higher",
        r.fall.time, r.fall.waypoint);
  }
  if (r.stays_standing)
    return absl::StrFormat("stands: standing through the %.1f s hold",
                           r.simulated_seconds - r.plan_end);
  if (r.ends_standing) {
    return absl::StrFormat("ends standing but not throughout the hold (not standing at t = %.2f s)",
                           *r.first_not_standing);
  }
  return absl::StrFormat("does not stand: not standing at t = %.2f s, %.2f s into the hold",
                         r.first_not_standing.value_or(r.plan_end),
                         r.first_not_standing.value_or(r.plan_end) - r.plan_end);
}

std::string Summary(const robot::RobotModel& model, const ReplayReport& r) {
  int peak_joint = 0;
  double peak_ratio = 0.0;
  for (int j = 0; j < r.peak_torque.size(); ++j) {
    const double ratio = r.torque_limits[j] > 0.0 ? r.peak_torque[j] / r.torque_limits[j] : 0.0;
    if (ratio > peak_ratio) peak_ratio = ratio, peak_joint = j;
  }
  return absl::StrFormat(
      "%s; worst deviation %.3f m (%s near waypoint %d, t = %.2f s), %.3f m during the plan (%s "
      "near waypoint "
      "%d); %d off-plan contact change%s; peak torque %.0f%% of the limit (%s); %.1f s simulated "
      "in %.2f s CPU",
      Verdict(r), r.worst.distance, r.worst.point, r.worst.waypoint, r.worst.time,
      r.worst_in_plan.distance, r.worst_in_plan.point, r.worst_in_plan.waypoint, r.off_plan.size(),
      r.off_plan.size() == 1 ? "" : "s", 100.0 * peak_ratio, model.joints()[peak_joint].name,
      r.simulated_seconds, r.cpu_seconds);
}

}  // namespace

absl::StatusOr<ReplayReport> Replay(const robot::RobotModel& model, const geometry::Surface& ground,
                                    const std::vector<pim::Waypoint>& waypoints,
                                    const Eigen::VectorXd& torque_limits,
                                    const pim::StandingGoal& standing,
                                    const ReplayOptions& options) {
  const double cpu_start = ThreadCpuSeconds();
  if (absl::Status s = CheckReplayInput(model, ground, waypoints, torque_limits, standing, options);
      !s.ok()) {
    return s;
  }
  // Between the stages that do not poll (writing and compiling the model: tens of ms).
  if (options.stop.ShouldStop()) return options.stop.Status("MuJoCo replay");
  MjcfOptions mjcf = options.mjcf;
  mjcf.torque_limits = torque_limits;
  absl::StatusOr<std::string> xml = MjcfFor(model, ground, mjcf);
  if (!xml.ok()) return xml.status();
  absl::StatusOr<MujocoModel> sim = MujocoModel::FromMjcf(*xml);
  if (!sim.ok()) return sim.status();
  if (options.stop.ShouldStop()) return options.stop.Status("MuJoCo replay");
  Replayer replayer(model, ground, waypoints, torque_limits, standing, options, *sim);
  if (absl::Status s = replayer.Bind(); !s.ok()) return s;
  absl::Status run;
  // Warnings are read from the data's counters (CheckEngine), so their text is not kept.
  const absl::Status engine = RunGuarded([&] { run = replayer.Run(); }, nullptr);
  if (!engine.ok()) return engine;
  if (!run.ok()) return run;
  ReplayReport& report = replayer.report();
  report.cpu_seconds = ThreadCpuSeconds() - cpu_start;
  report.summary = Summary(model, report);
  return std::move(report);
}

}  // namespace foothold::sim
