// foothold.v1.Registry over the store: surfaces validated by core/geometry and robots by
// core/robot, stored in their canonical form with a content hash.
#ifndef FOOTHOLD_SERVER_REGISTRY_SERVICE_H_
#define FOOTHOLD_SERVER_REGISTRY_SERVICE_H_

#include "foothold/v1/registry.grpc.pb.h"
#include "server/auth.h"
#include "server/map_manager.h"
#include "server/rpc_gate.h"
#include "storage/store.h"

namespace foothold::server {

class RegistryService final : public v1::Registry::CallbackService {
 public:
  RegistryService(storage::Store& store, MapManager& maps, RpcGate& gate, const Authorizer& auth)
      : store_(store), maps_(maps), gate_(gate), auth_(auth) {}

  grpc::ServerUnaryReactor* AddSurface(grpc::CallbackServerContext* ctx,
                                       const v1::AddSurfaceRequest* request,
                                       v1::AddSurfaceResponse* response) override;
  grpc::ServerUnaryReactor* GetSurface(grpc::CallbackServerContext* ctx,
                                       const v1::GetSurfaceRequest* request,
                                       v1::Surface* response) override;
  grpc::ServerUnaryReactor* ListSurfaces(grpc::CallbackServerContext* ctx,
                                         const v1::ListSurfacesRequest* request,
                                         v1::ListSurfacesResponse* response) override;
  grpc::ServerUnaryReactor* AddRobot(grpc::CallbackServerContext* ctx,
                                     const v1::AddRobotRequest* request,
                                     v1::AddRobotResponse* response) override;
  grpc::ServerUnaryReactor* GetRobot(grpc::CallbackServerContext* ctx,
                                     const v1::GetRobotRequest* request,
                                     v1::Robot* response) override;
  grpc::ServerUnaryReactor* ListRobots(grpc::CallbackServerContext* ctx,
                                       const v1::ListRobotsRequest* request,
                                       v1::ListRobotsResponse* response) override;

 private:
  storage::Store& store_;
  MapManager& maps_;
  RpcGate& gate_;
  const Authorizer& auth_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_REGISTRY_SERVICE_H_
