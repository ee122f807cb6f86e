// What every recovery-map tool works on, from its command line: a robot of deploy/robots
// (optionally with other joint ranges) on a ground of deploy/surfaces or from a file.
#ifndef FOOTHOLD_TOOLS_RECOVERY_TOOL_INPUTS_H_
#define FOOTHOLD_TOOLS_RECOVERY_TOOL_INPUTS_H_

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/robot/model.h"

namespace foothold::tools {

struct ToolInputs {
  std::string deploy_dir;  // default: bin/../share/foothold, as footholdd
  std::string robot = "skeleton5";
  // "knee=0:178,hip=-178:30" (degrees): other ranges for some joints, to ask which joint range
  // a result depends on. Empty: the robot's own.
  std::string joint_ranges;
  std::string ground = "flat";  // a name of deploy/surfaces, or a path (anything with a '/')
};

// Adds --deploy-dir, --robot, --joint-range and (when `with_ground`) --ground to `app`.
void AddInputFlags(CLI::App& app, ToolInputs& inputs, bool with_ground = true);

absl::StatusOr<robot::RobotModel> LoadRobot(const ToolInputs& inputs);
absl::StatusOr<geometry::Surface> LoadGround(const ToolInputs& inputs);

// `model` with the ranges of `spec` (as ToolInputs::joint_ranges); InvalidArgument naming
// the item that does not parse or the joint that does not exist.
absl::StatusOr<robot::RobotModel> WithJointRanges(const robot::RobotModel& model,
                                                  const std::string& spec);

// The value of `result`, or the status on stderr and exit(1): tools stop at their first error.
template <typename T>
T OrExit(absl::StatusOr<T> result, const std::string& what) {
  if (!result.ok()) {
    std::cerr << what << ": " << result.status() << "\n";
    std::exit(1);
  }
  return *std::move(result);
}

}  // namespace foothold::tools

#endif  // FOOTHOLD_TOOLS_RECOVERY_TOOL_INPUTS_H_
