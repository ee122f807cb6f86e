#include "server/maps_service.h"

#include "server/build_watch_reactor.h"
#include "server/guard.h"
#include "server/map_kinds.h"
#include "server/rpc_log.h"
#include "server/status.h"
#include "server/validate.h"

namespace foothold::server {
namespace {

grpc::ServerUnaryReactor* Reply(grpc::CallbackServerContext* ctx, std::string_view rpc,
                                const absl::Status& status) {
  LogRpcError(rpc, status);
  grpc::ServerUnaryReactor* reactor = ctx->DefaultReactor();
  reactor->Finish(ToGrpc(status));
  return reactor;
}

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

grpc::ServerUnaryReactor* MapsService::GetMap(grpc::CallbackServerContext* ctx,
                                              const v1::MapRef* request, v1::MapRecord* response) {
  return CatchAll(
      "GetMap",
      [&]() -> grpc::ServerUnaryReactor* {
        GatePass pass(gate_);
        if (!pass.entered()) return Reply(ctx, "GetMap", RpcGate::ClosedStatus());
        absl::Status name = ValidateName("name", request->name());
        if (!name.ok()) return Reply(ctx, "GetMap", name);
        absl::StatusOr<v1::MapRecord> record = maps_.Get(request->name());
        if (!record.ok()) return Reply(ctx, "GetMap", record.status());
        *response = *std::move(record);
        return Reply(ctx, "GetMap", absl::OkStatus());
      },
      [&](const absl::Status& error) { return Reply(ctx, "GetMap", error); });
}

grpc::ServerUnaryReactor* MapsService::ListMaps(grpc::CallbackServerContext* ctx,
                                                const v1::ListMapsRequest*,
                                                v1::ListMapsResponse* response) {
  return CatchAll(
      "ListMaps",
      [&]() -> grpc::ServerUnaryReactor* {
        GatePass pass(gate_);
        if (!pass.entered()) return Reply(ctx, "ListMaps", RpcGate::ClosedStatus());
        absl::StatusOr<std::vector<v1::MapRecord>> records = maps_.List();
        if (!records.ok()) return Reply(ctx, "ListMaps", records.status());
        for (v1::MapRecord& r : *records) *response->add_maps() = std::move(r);
        return Reply(ctx, "ListMaps", absl::OkStatus());
      },
      [&](const absl::Status& error) { return Reply(ctx, "ListMaps", error); });
}

grpc::ServerUnaryReactor* MapsService::ExportMap(grpc::CallbackServerContext* ctx,
                                                 const v1::MapRef* request,
                                                 v1::ExportMapResponse* response) {
  return CatchAll(
      "ExportMap",
      [&]() -> grpc::ServerUnaryReactor* {
        GatePass pass(gate_);
        if (!pass.entered()) return Reply(ctx, "ExportMap", RpcGate::ClosedStatus());
        absl::Status name = ValidateName("name", request->name());
        if (!name.ok()) return Reply(ctx, "ExportMap", name);
        absl::StatusOr<std::shared_ptr<const LoadedMap>> map = maps_.Acquire(request->name());
        if (!map.ok()) return Reply(ctx, "ExportMap", map.status());
        absl::StatusOr<v1::MapRecord> record = maps_.Get(request->name());
        if (!record.ok()) return Reply(ctx, "ExportMap", record.status());
        *response->mutable_map() = *std::move(record);
        Export((*map)->map, response);
        // The parameters exactly as given (the map itself keeps theta in radians).
        if (response->has_kstep() && response->map().spec().has_kstep()) {
          *response->mutable_kstep()->mutable_params() = response->map().spec().kstep();
        }
        if (response->has_kstep_gravity() && response->map().spec().has_kstep_gravity()) {
          *response->mutable_kstep_gravity()->mutable_params() =
              response->map().spec().kstep_gravity();
        }
        return Reply(ctx, "ExportMap", absl::OkStatus());
      },
      [&](const absl::Status& error) { return Reply(ctx, "ExportMap", error); });
}

grpc::ServerUnaryReactor* MapsService::DeleteMap(grpc::CallbackServerContext* ctx,
                                                 const v1::MapRef* request,
                                                 v1::DeleteMapResponse*) {
  return CatchAll(
      "DeleteMap",
      [&]() -> grpc::ServerUnaryReactor* {
        GatePass pass(gate_);
        if (!pass.entered()) return Reply(ctx, "DeleteMap", RpcGate::ClosedStatus());
        if (absl::Status auth = auth_.Check(*ctx, "DeleteMap"); !auth.ok()) {
          return Reply(ctx, "DeleteMap", auth);
        }
        absl::Status name = ValidateName("name", request->name());
        if (!name.ok()) return Reply(ctx, "DeleteMap", name);
        return Reply(ctx, "DeleteMap", maps_.Delete(request->name()));
      },
      [&](const absl::Status& error) { return Reply(ctx, "DeleteMap", error); });
}

grpc::ServerUnaryReactor* MapsService::CancelBuild(grpc::CallbackServerContext* ctx,
                                                   const v1::MapRef* request,
                                                   v1::MapRecord* response) {
  return CatchAll(
      "CancelBuild",
      [&]() -> grpc::ServerUnaryReactor* {
        GatePass pass(gate_);
        if (!pass.entered()) return Reply(ctx, "CancelBuild", RpcGate::ClosedStatus());
        if (absl::Status auth = auth_.Check(*ctx, "CancelBuild"); !auth.ok()) {
          return Reply(ctx, "CancelBuild", auth);
        }
        absl::Status name = ValidateName("name", request->name());
        if (!name.ok()) return Reply(ctx, "CancelBuild", name);
        absl::StatusOr<v1::MapRecord> record = maps_.Cancel(request->name());
        if (!record.ok()) return Reply(ctx, "CancelBuild", record.status());
        *response = *std::move(record);
        return Reply(ctx, "CancelBuild", absl::OkStatus());
      },
      [&](const absl::Status& error) { return Reply(ctx, "CancelBuild", error); });
}

}  // namespace foothold::server
