#include "server/map_artifact.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <memory>

#include "core/geometry/surface_json.h"
#include "core/robot/urdf_import.h"
#include "server/fmt_absl.h"
#include "server/map_kinds.h"
#include "server/validate.h"

namespace foothold::server {

absl::StatusOr<storage::MapArtifact> ArtifactOf(storage::Store& store, std::string_view name) {
  absl::StatusOr<storage::MapRow> row = store.GetMap(name);
  if (!row.ok()) return row.status();
  if (row->state != storage::MapState::kReady) {
    return absl::FailedPreconditionError(
        fmt::format("map '{}' is {}, not ready: only ready maps export", name,
                    storage::MapStateName(row->state)));
  }
  storage::MapArtifact a;
  a.name = row->name;
  a.spec = row->spec;
  a.stats_json = row->stats_json;
  a.build_seconds = row->build_seconds;
  absl::StatusOr<storage::SurfaceRow> surface = store.GetSurface(row->surface_name);
  if (!surface.ok()) return surface.status();
  a.surface_name = surface->name;
  a.surface_json = surface->json;
  if (const std::string robot = storage::RobotOf(row->spec); !robot.empty()) {
    absl::StatusOr<storage::RobotRow> r = store.GetRobot(robot);
    if (!r.ok()) return r.status();
    a.robot_name = r->name;
    a.robot_urdf = r->urdf;
    a.robot_contacts_json = r->contacts_json;
  }
  absl::StatusOr<std::string> blob = store.ReadMapBlob(row->id);
  if (!blob.ok()) return blob.status();
  a.blob = *std::move(blob);
  return a;
}

namespace {

// The map must load against the artifact's own surface and robot before anything is written.
absl::Status CheckLoads(const storage::MapArtifact& a) {
  absl::StatusOr<geometry::Surface> surface = geometry::ParseSurfaceJson(a.surface_json);
  if (!surface.ok()) {
    return absl::InvalidArgumentError(fmt::format("the artifact's surface '{}' does not parse: {}",
                                                  a.surface_name, surface.status().message()));
  }
  std::shared_ptr<const robot::RobotModel> robot;
  if (!a.robot_name.empty()) {
    absl::StatusOr<robot::RobotModel> model =
        robot::ParseRobot(a.robot_urdf, a.robot_contacts_json);
    if (!model.ok()) {
      return absl::InvalidArgumentError(fmt::format("the artifact's robot '{}' does not parse: {}",
                                                    a.robot_name, model.status().message()));
    }
    robot = std::make_shared<const robot::RobotModel>(*std::move(model));
  }
  KindInputs inputs{
      std::make_shared<const geometry::Surface>(*std::move(surface)),
      [&](std::string_view name) -> absl::StatusOr<std::shared_ptr<const robot::RobotModel>> {
        if (robot && name == a.robot_name) return robot;
        return absl::InvalidArgumentError(fmt::format(
            "the artifact's map needs robot '{}', which the artifact does not carry", name));
      }};
  absl::StatusOr<AnyMap> map = LoadMap(a.spec, a.blob, inputs);
  if (!map.ok()) {
    return absl::Status(
        map.status().code() == absl::StatusCode::kInvalidArgument
            ? absl::StatusCode::kInvalidArgument
            : absl::StatusCode::kDataLoss,
        fmt::format("the artifact's map does not load: {}", map.status().message()));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<Imported> ImportArtifact(storage::Store& store, MapManager& maps,
                                        std::string_view bytes, std::string name) {
  absl::StatusOr<storage::MapArtifact> a = storage::DecodeArtifact(bytes);
  if (!a.ok()) return a.status();
  if (name.empty()) name = a->name;
  if (absl::Status st = ValidateName("name", name); !st.ok()) return st;
  if (absl::Status st = ValidateName("surface", a->surface_name); !st.ok()) return st;
  if (absl::Status st = CheckLoads(*a); !st.ok()) return st;
  absl::StatusOr<storage::ImportMapResult> result = store.ImportMap(name, *a);
  if (!result.ok()) return result.status();
  if (!result->existing) maps.AddReady(result->map.name, result->map.id);
  const std::string id = storage::ContentId(*a);
  spdlog::info("map '{}' (id {}) {} from artifact {} ({} bytes)", result->map.name, result->map.id,
               result->existing ? "already here, not imported" : "imported", id.substr(0, 12),
               bytes.size());
  return Imported{*std::move(result), id};
}

}  // namespace foothold::server
