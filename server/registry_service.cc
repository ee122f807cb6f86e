#include "server/registry_service.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/geometry/surface_json.h"
#include "core/pim/recovery_query.h"
#include "core/statics/margin.h"
#include "server/guard.h"
#include "server/records.h"
#include "server/robots.h"
#include "server/rpc_log.h"
#include "server/status.h"
#include "server/unary_rpc.h"
#include "server/validate.h"
#include "text/quote.h"

namespace foothold::server {
namespace {

// The wire record of a stored surface, with its geometry (parsed once, cached by `maps`).
absl::StatusOr<v1::Surface> SurfaceRecord(MapManager& maps, const storage::SurfaceRow& row) {
  absl::StatusOr<std::shared_ptr<const geometry::Surface>> surface = maps.SurfaceFor(row.name);
  if (!surface.ok()) return surface.status();
  return SurfaceFromRow(row, **surface);
}

}  // namespace

grpc::ServerUnaryReactor* RegistryService::AddSurface(grpc::CallbackServerContext* ctx,
                                                      const v1::AddSurfaceRequest* request,
                                                      v1::AddSurfaceResponse* response) {
  return ServeUnary("AddSurface", gate_, [&]() -> absl::Status {
    const std::string rpc = "AddSurface";
    if (absl::Status auth = auth_.Check(*ctx, rpc); !auth.ok()) return auth;
    if (request->json().empty()) return absl::InvalidArgumentError("json is empty");
    absl::StatusOr<geometry::Surface> surface = geometry::ParseSurfaceJson(request->json());
    if (!surface.ok()) {
      return absl::Status(surface.status().code(),
                          fmt::format("json: {}", surface.status().message()));
    }
    if (!request->name().empty()) {
      absl::Status name = ValidateName("name", request->name());
      if (!name.ok()) return name;
      surface = geometry::MakeSurface(request->name(), surface->loops());
      if (!surface.ok()) return surface.status();
    } else {
      absl::Status name = ValidateName("json.name", surface->name());
      if (!name.ok()) return name;
    }
    absl::StatusOr<storage::PutSurfaceResult> put =
        store_.PutSurface(surface->name(), geometry::SurfaceToJson(*surface));
    if (!put.ok()) return put.status();
    *response->mutable_surface() = SurfaceFromRow(put->surface, *surface);
    response->set_created(put->created);
    if (put->created) {
      spdlog::info("surface '{}' registered (sha256 {})", put->surface.name,
                   put->surface.content_hash.substr(0, 12));
    }
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::GetSurface(grpc::CallbackServerContext*,
                                                      const v1::GetSurfaceRequest* request,
                                                      v1::Surface* response) {
  return ServeUnary("GetSurface", gate_, [&]() -> absl::Status {
    absl::Status name = ValidateName("name", request->name());
    if (!name.ok()) return name;
    absl::StatusOr<storage::SurfaceRow> row = store_.GetSurface(request->name());
    if (!row.ok()) return row.status();
    absl::StatusOr<v1::Surface> surface = SurfaceRecord(maps_, *row);
    if (surface.ok()) *response = *std::move(surface);
    return surface.status();
  });
}

grpc::ServerUnaryReactor* RegistryService::ListSurfaces(grpc::CallbackServerContext*,
                                                        const v1::ListSurfacesRequest*,
                                                        v1::ListSurfacesResponse* response) {
  return ServeUnary("ListSurfaces", gate_, [&]() -> absl::Status {
    absl::StatusOr<std::vector<storage::SurfaceRow>> rows = store_.ListSurfaces();
    if (!rows.ok()) return rows.status();
    for (const storage::SurfaceRow& row : *rows) {
      absl::StatusOr<v1::Surface> surface = SurfaceRecord(maps_, row);
      if (!surface.ok()) return surface.status();
      *response->add_surfaces() = *std::move(surface);
    }
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::AddRobot(grpc::CallbackServerContext* ctx,
                                                    const v1::AddRobotRequest* request,
                                                    v1::AddRobotResponse* response) {
  return ServeUnary("AddRobot", gate_, [&]() -> absl::Status {
    const std::string rpc = "AddRobot";
    if (absl::Status auth = auth_.Check(*ctx, rpc); !auth.ok()) return auth;
    absl::StatusOr<RegisteredRobot> added =
        RegisterRobot(store_, request->urdf(), request->contacts_json());
    if (!added.ok()) return added.status();
    *response->mutable_robot() = RobotFromRow(added->put.robot, added->model);
    response->set_created(added->put.created);
    const pim::Abilities abilities = pim::AssessOnFlatGround(added->model, statics::kDefaultMargin);
    for (const std::string& p : abilities.fallen_poses) response->add_fallen_poses(p);
    for (const std::string& p : abilities.missing_poses) response->add_missing_poses(p);
    response->set_can_stand(abilities.can_stand);
    if (!abilities.can_stand) {
      response->set_warning("robot " + QuoteText(added->put.robot.name) +
                            " cannot stand: " + abilities.cannot_stand);
    }
    if (added->put.created) {
      spdlog::info("robot '{}' registered (sha256 {})", added->put.robot.name,
                   added->put.robot.content_hash.substr(0, 12));
    }
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::GetRobot(grpc::CallbackServerContext*,
                                                    const v1::GetRobotRequest* request,
                                                    v1::Robot* response) {
  return ServeUnary("GetRobot", gate_, [&]() -> absl::Status {
    absl::Status name = ValidateName("name", request->name());
    if (!name.ok()) return name;
    absl::StatusOr<storage::RobotRow> row = store_.GetRobot(request->name());
    if (!row.ok()) return row.status();
    absl::StatusOr<std::shared_ptr<const robot::RobotModel>> model = maps_.RobotFor(row->name);
    if (!model.ok()) return model.status();
    *response = RobotFromRow(*row, **model);
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RegistryService::ListRobots(grpc::CallbackServerContext*,
                                                      const v1::ListRobotsRequest*,
                                                      v1::ListRobotsResponse* response) {
  return ServeUnary("ListRobots", gate_, [&]() -> absl::Status {
    absl::StatusOr<std::vector<storage::RobotRow>> rows = store_.ListRobots();
    if (!rows.ok()) return rows.status();
    for (const storage::RobotRow& row : *rows) {
      absl::StatusOr<std::shared_ptr<const robot::RobotModel>> model = maps_.RobotFor(row.name);
      if (model.ok()) {
        *response->add_robots() = RobotFromRow(row, **model);
        continue;
      }
      // One stored robot that no longer parses must not hide the others: listed without its
      // joints and contacts (its builds say why).
      spdlog::error("rpc ListRobots: {}", BoundMessage(model.status().message()));
      v1::Robot* r = response->add_robots();
      r->set_name(row.name);
      r->set_content_hash(row.content_hash);
      r->set_urdf(row.urdf);
      r->set_contacts_json(row.contacts_json);
      r->set_created_unix_ms(row.created_ms);
    }
    return absl::OkStatus();
  });
}

}  // namespace foothold::server
