// foothold.v1.Artifacts: map artifacts streamed out of and into the daemon in chunks.
#ifndef FOOTHOLD_SERVER_ARTIFACTS_SERVICE_H_
#define FOOTHOLD_SERVER_ARTIFACTS_SERVICE_H_

#include <cstddef>

#include "foothold/v1/artifacts.grpc.pb.h"
#include "server/auth.h"
#include "server/map_manager.h"
#include "server/rpc_gate.h"
#include "storage/store.h"

namespace foothold::server {

class ArtifactsService final : public v1::Artifacts::CallbackService {
 public:
  // `max_bytes`: the largest artifact an import accepts (RESOURCE_EXHAUSTED beyond).
  ArtifactsService(storage::Store& store, MapManager& maps, RpcGate& gate, const Authorizer& auth,
                   std::size_t max_bytes)
      : store_(store), maps_(maps), gate_(gate), auth_(auth), max_bytes_(max_bytes) {}

  grpc::ServerWriteReactor<v1::ArtifactChunk>* ExportArtifact(
      grpc::CallbackServerContext* ctx, const v1::ExportArtifactRequest* request) override;
  grpc::ServerReadReactor<v1::ImportArtifactChunk>* ImportArtifact(
      grpc::CallbackServerContext* ctx, v1::ImportArtifactResponse* response) override;

 private:
  storage::Store& store_;
  MapManager& maps_;
  RpcGate& gate_;
  const Authorizer& auth_;
  const std::size_t max_bytes_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_ARTIFACTS_SERVICE_H_
