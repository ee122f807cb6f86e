#include "server/robots.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/geometry/surface_json.h"
#include "core/robot/urdf_import.h"
#include "server/fmt_absl.h"
#include "server/validate.h"

namespace foothold::server {
namespace {

absl::StatusOr<std::string> ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(fmt::format("cannot read default input {}", path));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

absl::StatusOr<RegisteredRobot> RegisterRobot(storage::Store& store, std::string_view urdf,
                                              std::string_view contacts_json) {
  if (urdf.empty()) return absl::InvalidArgumentError("urdf is empty");
  if (contacts_json.empty()) return absl::InvalidArgumentError("contacts_json is empty");
  absl::StatusOr<robot::RobotModel> model = robot::ParseRobot(urdf, contacts_json);
  if (!model.ok()) {
    return absl::InvalidArgumentError(fmt::format("robot: {}", model.status().message()));
  }
  if (absl::Status name = ValidateName("urdf robot name", model->name()); !name.ok()) return name;
  // The parser accepted it, so it is a JSON object; sorted keys make it canonical.
  const nlohmann::json sidecar = nlohmann::json::parse(contacts_json, nullptr, false);
  if (sidecar.is_discarded()) return absl::InvalidArgumentError("contacts_json is not JSON");
  absl::StatusOr<storage::PutRobotResult> put = store.PutRobot(model->name(), urdf, sidecar.dump());
  if (!put.ok()) return put.status();
  return RegisteredRobot{*std::move(put), *std::move(model)};
}

v1::Robot RobotFromRow(const storage::RobotRow& row, const robot::RobotModel& model) {
  v1::Robot r;
  r.set_name(row.name);
  r.set_content_hash(row.content_hash);
  r.set_urdf(row.urdf);
  r.set_contacts_json(row.contacts_json);
  for (const robot::Joint& j : model.joints()) {
    r.add_joints(j.name);
    r.add_torque_limits(j.torque_limit);
  }
  for (const robot::ContactPoint& c : model.contacts()) r.add_contacts(c.name);
  r.set_created_unix_ms(row.created_ms);
  return r;
}

absl::Status RegisterDefaults(storage::Store& store, const std::string& deploy_dir) {
  for (const char* name : {"skeleton5", "skeleton5-deep-knee", "ankle6"}) {
    absl::StatusOr<std::string> urdf = ReadText(fmt::format("{}/robots/{}.urdf", deploy_dir, name));
    if (!urdf.ok()) return urdf.status();
    absl::StatusOr<std::string> contacts =
        ReadText(fmt::format("{}/robots/{}.contacts.json", deploy_dir, name));
    if (!contacts.ok()) return contacts.status();
    absl::StatusOr<RegisteredRobot> robot = RegisterRobot(store, *urdf, *contacts);
    if (robot.ok()) {
      if (robot->put.created) {
        spdlog::info("default robot '{}' registered (sha256 {})", name,
                     robot->put.robot.content_hash.substr(0, 12));
      }
    } else if (absl::IsAlreadyExists(robot.status())) {
      spdlog::warn("default robot not registered: {}", robot.status().message());
    } else {
      return absl::Status(robot.status().code(),
                          fmt::format("default robot {}: {}", name, robot.status().message()));
    }
  }
  for (const char* name : {"flat", "incline10", "curved"}) {
    absl::StatusOr<std::string> text =
        ReadText(fmt::format("{}/surfaces/{}.json", deploy_dir, name));
    if (!text.ok()) return text.status();
    absl::StatusOr<geometry::Surface> surface = geometry::ParseSurfaceJson(*text);
    if (!surface.ok()) {
      return absl::Status(surface.status().code(),
                          fmt::format("default surface {}: {}", name, surface.status().message()));
    }
    absl::StatusOr<storage::PutSurfaceResult> put =
        store.PutSurface(surface->name(), geometry::SurfaceToJson(*surface));
    if (put.ok()) {
      if (put->created) spdlog::info("default surface '{}' registered", surface->name());
    } else if (absl::IsAlreadyExists(put.status())) {
      spdlog::warn("default surface not registered: {}", put.status().message());
    } else {
      return put.status();
    }
  }
  return absl::OkStatus();
}

}  // namespace foothold::server
