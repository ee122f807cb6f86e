#include "server/planner_service.h"

#include <mutex>

#include "server/map_kinds.h"
#include "server/rpc_log.h"
#include "server/status.h"
#include "server/validate.h"

namespace foothold::server {
namespace {

// The client's deadline on the steady clock (none when the client set none).
std::optional<std::chrono::steady_clock::time_point> SteadyDeadline(
    const grpc::ServerContextBase& ctx) {
  const auto deadline = ctx.deadline();
  if (deadline >= std::chrono::system_clock::time_point::max() - std::chrono::hours(24 * 365)) {
    return std::nullopt;
  }
  return std::chrono::steady_clock::now() + (deadline - std::chrono::system_clock::now());
}

// Reads an item, answers it, writes the answer, reads the next: answers stay in order and
// at most one item is buffered per stream (backpressure for huge batches).
class PlanBatchReactor final
    : public grpc::ServerBidiReactor<v1::PlanBatchItem, v1::PlanBatchResult> {
 public:
  PlanBatchReactor(PlannerService& planner, grpc::CallbackServerContext* ctx)
      : planner_(planner), ctx_(ctx) {
    StartRead(&item_);
  }

  void OnReadDone(bool ok) override {
    if (!ok) {  // the client finished sending (or went away)
      Finish(grpc::Status::OK);
      return;
    }
    if (ctx_->IsCancelled()) {
      Finish(grpc::Status(grpc::StatusCode::CANCELLED, "batch cancelled"));
      return;
    }
    result_.Clear();
    result_.set_id(item_.id());
    absl::StatusOr<v1::PlanResponse> plan = planner_.PlanOne(item_.request(), *ctx_);
    if (plan.ok()) {
      *result_.mutable_plan() = *std::move(plan);
    } else {
      LogRpcError("PlanBatch item", plan.status());
      result_.mutable_error()->set_code(static_cast<int>(plan.status().code()));
      result_.mutable_error()->set_message(std::string(plan.status().message()));
    }
    StartWrite(&result_);
  }

  void OnWriteDone(bool ok) override {
    if (!ok) {
      Finish(grpc::Status(grpc::StatusCode::CANCELLED, "stream closed"));
      return;
    }
    StartRead(&item_);
  }

  void OnDone() override {
    RpcGate& gate = planner_.gate();
    delete this;
    gate.Exit();
  }

 private:
  PlannerService& planner_;
  grpc::CallbackServerContext* ctx_;
  v1::PlanBatchItem item_;
  v1::PlanBatchResult result_;
};

// A batch refused at the door (the server is draining).
class RefusedBatch final : public grpc::ServerBidiReactor<v1::PlanBatchItem, v1::PlanBatchResult> {
 public:
  RefusedBatch() { Finish(ToGrpc(RpcGate::ClosedStatus())); }
  void OnDone() override { delete this; }
};

}  // namespace

absl::StatusOr<v1::PlanResponse> PlannerService::PlanOne(const v1::PlanRequest& request,
                                                         const grpc::ServerContextBase& ctx) {
  absl::Status name = ValidateName("map", request.map());
  if (!name.ok()) return name;
  absl::StatusOr<std::shared_ptr<const LoadedMap>> map = maps_.Acquire(request.map());
  if (!map.ok()) return map.status();
  return server::Plan((*map)->map, request, SteadyDeadline(ctx));
}

grpc::ServerUnaryReactor* PlannerService::Plan(grpc::CallbackServerContext* ctx,
                                               const v1::PlanRequest* request,
                                               v1::PlanResponse* response) {
  GatePass pass(gate_);
  grpc::ServerUnaryReactor* reactor = ctx->DefaultReactor();
  if (!pass.entered()) {
    reactor->Finish(ToGrpc(RpcGate::ClosedStatus()));
    return reactor;
  }
  absl::StatusOr<v1::PlanResponse> plan = PlanOne(*request, *ctx);
  if (plan.ok()) {
    *response = *std::move(plan);
    reactor->Finish(grpc::Status::OK);
  } else {
    LogRpcError("Plan", plan.status());
    reactor->Finish(ToGrpc(plan.status()));
  }
  return reactor;
}

grpc::ServerBidiReactor<v1::PlanBatchItem, v1::PlanBatchResult>* PlannerService::PlanBatch(
    grpc::CallbackServerContext* ctx) {
  if (!gate_.Enter()) return new RefusedBatch();
  return new PlanBatchReactor(*this, ctx);
}

}  // namespace foothold::server
