// foothold.v1.Planner: plans answered inline on gRPC's callback threads (a plan is
// microseconds; the map comes from the cache).
#ifndef FOOTHOLD_SERVER_PLANNER_SERVICE_H_
#define FOOTHOLD_SERVER_PLANNER_SERVICE_H_

#include "absl/status/statusor.h"
#include "foothold/v1/planner.grpc.pb.h"
#include "server/map_manager.h"
#include "server/rpc_gate.h"

namespace foothold::server {

class PlannerService final : public v1::Planner::CallbackService {
 public:
  PlannerService(MapManager& maps, RpcGate& gate) : maps_(maps), gate_(gate) {}
  RpcGate& gate() { return gate_; }

  grpc::ServerUnaryReactor* Plan(grpc::CallbackServerContext* ctx, const v1::PlanRequest* request,
                                 v1::PlanResponse* response) override;
  grpc::ServerBidiReactor<v1::PlanBatchItem, v1::PlanBatchResult>* PlanBatch(
      grpc::CallbackServerContext* ctx) override;

  // Shared by both RPCs.
  // `ctx` gives the deadline the plan honours.
  absl::StatusOr<v1::PlanResponse> PlanOne(const v1::PlanRequest& request,
                                           const grpc::ServerContextBase& ctx);

 private:
  MapManager& maps_;
  RpcGate& gate_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_PLANNER_SERVICE_H_
