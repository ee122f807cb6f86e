// foothold.v1.Maps: thin gRPC edge over MapManager.
#ifndef FOOTHOLD_SERVER_MAPS_SERVICE_H_
#define FOOTHOLD_SERVER_MAPS_SERVICE_H_

#include "foothold/v1/maps.grpc.pb.h"
#include "server/auth.h"
#include "server/map_manager.h"
#include "server/rpc_gate.h"

namespace foothold::server {

class MapsService final : public v1::Maps::CallbackService {
 public:
  MapsService(MapManager& maps, RpcGate& gate, const Authorizer& auth)
      : maps_(maps), gate_(gate), auth_(auth) {}

  grpc::ServerWriteReactor<v1::BuildMapEvent>* BuildMap(
      grpc::CallbackServerContext* ctx, const v1::BuildMapRequest* request) override;
  grpc::ServerWriteReactor<v1::BuildMapEvent>* WatchMap(grpc::CallbackServerContext* ctx,
                                                        const v1::MapRef* request) override;
  grpc::ServerUnaryReactor* GetMap(grpc::CallbackServerContext* ctx, const v1::MapRef* request,
                                   v1::MapRecord* response) override;
  grpc::ServerUnaryReactor* ListMaps(grpc::CallbackServerContext* ctx,
                                     const v1::ListMapsRequest* request,
                                     v1::ListMapsResponse* response) override;
  grpc::ServerUnaryReactor* ExportMap(grpc::CallbackServerContext* ctx, const v1::MapRef* request,
                                      v1::ExportMapResponse* response) override;
  grpc::ServerUnaryReactor* DeleteMap(grpc::CallbackServerContext* ctx, const v1::MapRef* request,
                                      v1::DeleteMapResponse* response) override;
  grpc::ServerUnaryReactor* CancelBuild(grpc::CallbackServerContext* ctx, const v1::MapRef* request,
                                        v1::MapRecord* response) override;

 private:
  MapManager& maps_;
  RpcGate& gate_;
  const Authorizer& auth_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_MAPS_SERVICE_H_
