// foothold.v1.Planner. K-step plans (microseconds) are answered inline on gRPC's callback
// threads; recovery plans (milliseconds) go to the PlanPool, so that they neither hold the
// threads that poll the sockets nor pile up without bound (plan_pool.h); so do replays in
// MuJoCo (Simulate). Batches keep their order: one item in flight per stream.
#ifndef FOOTHOLD_SERVER_PLANNER_SERVICE_H_
#define FOOTHOLD_SERVER_PLANNER_SERVICE_H_

#include <memory>

#include "absl/status/statusor.h"
#include "core/common/termination.h"
#include "foothold/v1/planner.grpc.pb.h"
#include "server/map_growth.h"
#include "server/map_manager.h"
#include "server/plan_pool.h"
#include "server/rpc_gate.h"

namespace foothold::server {

class PlannerService final : public v1::Planner::CallbackService {
 public:
  PlannerService(MapManager& maps, MapGrowth& growth, RpcGate& gate, PlanPool& pool)
      : maps_(maps), growth_(growth), gate_(gate), pool_(pool) {}
  RpcGate& gate() { return gate_; }

  grpc::ServerUnaryReactor* Plan(grpc::CallbackServerContext* ctx, const v1::PlanRequest* request,
                                 v1::PlanResponse* response) override;
  grpc::ServerBidiReactor<v1::PlanBatchItem, v1::PlanBatchResult>* PlanBatch(
      grpc::CallbackServerContext* ctx) override;
  // A replay in MuJoCo, on a planning thread like a recovery plan (seconds of CPU).
  grpc::ServerUnaryReactor* Simulate(grpc::CallbackServerContext* ctx,
                                     const v1::SimulateRequest* request,
                                     v1::SimulateResponse* response) override;

  using Done = std::function<void(absl::StatusOr<v1::PlanResponse>)>;
  // Answers `request` and calls `done` exactly once: inline for a K-step map or an error found
  // at once, else from a planning thread, which polls `stop` (the call's deadline and its
  // cancellation) while it plans. `request` must stay valid until then. `unbounded`: wait in
  // the pool's queue even when it is full.
  void PlanOne(const v1::PlanRequest& request, const Termination& stop, bool unbounded, Done done);

 private:
  MapManager& maps_;
  MapGrowth& growth_;
  RpcGate& gate_;
  PlanPool& pool_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_PLANNER_SERVICE_H_
