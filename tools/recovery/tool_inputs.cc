#include "tools/recovery/tool_inputs.h"

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <system_error>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "core/geometry/surface_json.h"
#include "core/robot/urdf_import.h"

namespace foothold::tools {
namespace {

// bin/../share/foothold of the running tool (the build tree links it to deploy/).
std::string DefaultDeployDir() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? "share/foothold" : (exe.parent_path().parent_path() / "share/foothold").string();
}

absl::StatusOr<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read ", path));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

void AddInputFlags(CLI::App& app, ToolInputs& inputs, bool with_ground) {
  inputs.deploy_dir = DefaultDeployDir();
  app.add_option("--deploy-dir", inputs.deploy_dir, "where robots/ and surfaces/ are")
      ->capture_default_str();
  app.add_option("--robot", inputs.robot,
                 "a robot of deploy/robots (NAME.urdf, NAME.contacts.json)")
      ->capture_default_str();
  app.add_option("--joint-range", inputs.joint_ranges,
                 "other joint ranges in degrees, e.g. knee=0:170,hip=-178:30");
  if (with_ground) {
    app.add_option("--ground", inputs.ground, "a ground of deploy/surfaces, or a surface JSON file")
        ->capture_default_str();
  }
}

absl::StatusOr<robot::RobotModel> LoadRobot(const ToolInputs& inputs) {
  const std::string dir = inputs.deploy_dir + "/robots/";
  absl::StatusOr<robot::RobotModel> model =
      robot::LoadRobotFiles(dir + inputs.robot + ".urdf", dir + inputs.robot + ".contacts.json");
  if (!model.ok() || inputs.joint_ranges.empty()) return model;
  return WithJointRanges(*model, inputs.joint_ranges);
}

absl::StatusOr<geometry::Surface> LoadGround(const ToolInputs& inputs) {
  const std::string path = inputs.ground.find('/') != std::string::npos
                               ? inputs.ground
                               : inputs.deploy_dir + "/surfaces/" + inputs.ground + ".json";
  absl::StatusOr<std::string> text = ReadFile(path);
  if (!text.ok()) return text.status();
  return geometry::ParseSurfaceJson(*text);
}

absl::StatusOr<robot::RobotModel> WithJointRanges(const robot::RobotModel& model,
                                                  const std::string& spec) {
  std::vector<robot::Joint> joints = model.joints();
  for (absl::string_view item : absl::StrSplit(spec, ',', absl::SkipEmpty())) {
    const std::vector<absl::string_view> name_range = absl::StrSplit(item, '=');
    const std::vector<absl::string_view> bounds = name_range.size() == 2
                                                     ? absl::StrSplit(name_range[1], ':')
                                                     : std::vector<absl::string_view>{};
    double lower = 0.0, upper = 0.0;
    if (bounds.size() != 2 || !absl::SimpleAtod(bounds[0], &lower) ||
        !absl::SimpleAtod(bounds[1], &upper)) {
      return absl::InvalidArgumentError(
          absl::StrCat("--joint-range: '", item, "' is not NAME=LOWER:UPPER (degrees)"));
    }
    const std::optional<int> j = model.FindJoint(std::string(name_range[0]));
    if (!j) {
      return absl::InvalidArgumentError(absl::StrCat("--joint-range: robot '", model.name(),
                                                     "' has no joint '", name_range[0], "'"));
    }
    joints[*j].lower = lower * std::numbers::pi / 180.0;
    joints[*j].upper = upper * std::numbers::pi / 180.0;
  }
  return robot::MakeRobotModel(model.name(), model.links(), joints, model.contacts(),
                               model.default_friction());
}

}  // namespace foothold::tools
