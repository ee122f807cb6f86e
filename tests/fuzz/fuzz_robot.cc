// libFuzzer: a URDF and its contacts sidecar (core/robot/urdf_import.h), split at the first
// NUL byte. Either is refused with a message, or the model keeps the physical ranges.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/robot/urdf_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t split = input.find('\0');
  const std::string_view urdf = input.substr(0, split);
  const std::string_view sidecar = split == std::string_view::npos ? "" : input.substr(split + 1);
  absl::StatusOr<foothold::robot::RobotModel> model = foothold::robot::ParseRobot(urdf, sidecar);
  if (!model.ok()) {
    if (model.status().message().empty() || model.status().message().size() > 4096) std::abort();
    return 0;
  }
  namespace r = foothold::robot;
  if (model->num_joints() < 1 || model->num_joints() > r::kMaxJoints ||
      model->num_contacts() > r::kMaxContacts || !(model->total_mass() > 0.0) ||
      !(model->total_mass() <= r::kMaxMass * (r::kMaxJoints + 1))) {
    std::abort();
  }
  return 0;
}
