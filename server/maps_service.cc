#include "server/maps_service.h"

#include "server/build_watch_reactor.h"
#include "server/guard.h"
#include "server/map_kinds.h"
#include "server/rpc_log.h"
#include "server/status.h"
#include "server/unary_rpc.h"
#include "server/validate.h"

namespace foothold::server {
namespace {

// A write reactor that only reports an error.
class ErrorWriter final : public grpc::ServerWriteReactor<v1::BuildMapEvent> {
 public:
  explicit ErrorWriter(const absl::Status& status) { Finish(ToGrpc(status)); }
  void OnDone() override { delete this; }
};

// `gate` has been entered; the reactor (or this function, on error) exits it.
grpc::ServerWriteReactor<v1::BuildMapEvent>* Stream(std::string_view rpc, RpcGate& gate,
                                                    absl::StatusOr<MapManager::Started> started) {
  if (!started.ok()) {
    gate.Exit();
    LogRpcError(rpc, started.status());
    return new ErrorWriter(started.status());
  }
  return new BuildWatchReactor(std::move(started->job), std::move(started->record),
                               started->existing, &gate);
}

}  // namespace

grpc::ServerWriteReactor<v1::BuildMapEvent>* MapsService::BuildMap(
    grpc::CallbackServerContext* ctx, const v1::BuildMapRequest* request) {
  if (absl::Status auth = auth_.Check(*ctx, "BuildMap"); !auth.ok()) {
    LogRpcError("BuildMap", auth);
    return new ErrorWriter(auth);
  }
  if (!gate_.Enter()) return new ErrorWriter(RpcGate::ClosedStatus());
  return Stream(
      "BuildMap", gate_,
      CatchAll(
          "BuildMap", [&] { return maps_.StartBuild(*request); },
          [](absl::Status error) -> absl::StatusOr<MapManager::Started> { return error; }));
}

grpc::ServerWriteReactor<v1::BuildMapEvent>* MapsService::WatchMap(grpc::CallbackServerContext*,
                                                                   const v1::MapRef* request) {
  if (!gate_.Enter()) return new ErrorWriter(RpcGate::ClosedStatus());
  absl::Status name = ValidateName("name", request->name());
  if (!name.ok()) return Stream("WatchMap", gate_, name);
  return Stream(
      "WatchMap", gate_,
      CatchAll(
          "WatchMap", [&] { return maps_.Watch(request->name()); },
          [](absl::Status error) -> absl::StatusOr<MapManager::Started> { return error; }));
}

grpc::ServerUnaryReactor* MapsService::GetMap(grpc::CallbackServerContext*,
                                              const v1::MapRef* request, v1::MapRecord* response) {
  return ServeUnary("GetMap", gate_, [&]() -> absl::Status {
    absl::Status name = ValidateName("name", request->name());
    if (!name.ok()) return name;
    absl::StatusOr<v1::MapRecord> record = maps_.Get(request->name());
    if (!record.ok()) return record.status();
    *response = *std::move(record);
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* MapsService::ListMaps(grpc::CallbackServerContext*,
                                                const v1::ListMapsRequest*,
                                                v1::ListMapsResponse* response) {
  return ServeUnary("ListMaps", gate_, [&]() -> absl::Status {
    absl::StatusOr<std::vector<v1::MapRecord>> records = maps_.List();
    if (!records.ok()) return records.status();
    for (v1::MapRecord& r : *records) *response->add_maps() = std::move(r);
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* MapsService::ExportMap(grpc::CallbackServerContext*,
                                                 const v1::MapRef* request,
                                                 v1::ExportMapResponse* response) {
  return ServeUnary("ExportMap", gate_, [&]() -> absl::Status {
    absl::Status name = ValidateName("name", request->name());
    if (!name.ok()) return name;
    absl::StatusOr<std::shared_ptr<const LoadedMap>> map = maps_.Acquire(request->name());
    if (!map.ok()) return map.status();
    absl::StatusOr<v1::MapRecord> record = maps_.Get(request->name());
    if (!record.ok()) return record.status();
    *response->mutable_map() = *std::move(record);
    Export((*map)->map, response);
    // The parameters exactly as given (the map itself keeps theta in radians).
    if (response->has_kstep() && response->map().spec().has_kstep()) {
      *response->mutable_kstep()->mutable_params() = response->map().spec().kstep();
    }
    if (response->has_kstep_gravity() && response->map().spec().has_kstep_gravity()) {
      *response->mutable_kstep_gravity()->mutable_params() = response->map().spec().kstep_gravity();
    }
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* MapsService::DeleteMap(grpc::CallbackServerContext* ctx,
                                                 const v1::MapRef* request,
                                                 v1::DeleteMapResponse*) {
  return ServeUnary("DeleteMap", gate_, [&]() -> absl::Status {
    if (absl::Status auth = auth_.Check(*ctx, "DeleteMap"); !auth.ok()) {
      return auth;
    }
    absl::Status name = ValidateName("name", request->name());
    if (!name.ok()) return name;
    return maps_.Delete(request->name());
  });
}

grpc::ServerUnaryReactor* MapsService::CancelBuild(grpc::CallbackServerContext* ctx,
                                                   const v1::MapRef* request,
                                                   v1::MapRecord* response) {
  return ServeUnary("CancelBuild", gate_, [&]() -> absl::Status {
    if (absl::Status auth = auth_.Check(*ctx, "CancelBuild"); !auth.ok()) {
      return auth;
    }
    absl::Status name = ValidateName("name", request->name());
    if (!name.ok()) return name;
    absl::StatusOr<v1::MapRecord> record = maps_.Cancel(request->name());
    if (!record.ok()) return record.status();
    *response = *std::move(record);
    return absl::OkStatus();
  });
}

}  // namespace foothold::server
