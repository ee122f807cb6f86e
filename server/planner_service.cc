#include "server/planner_service.h"

#include <fmt/format.h>

#include <algorithm>
#include <mutex>
#include <variant>

#include "server/guard.h"
#include "server/map_kinds.h"
#include "server/rpc_log.h"
#include "server/simulate.h"
#include "server/status.h"
#include "server/unary_reactor.h"
#include "server/validate.h"
#include "text/quote.h"

namespace foothold::server {
namespace {

// The longest one plan may run, whatever the client's deadline: a plan polls its deadline,
// so this bounds how long a shutdown can wait for it.
constexpr std::chrono::seconds kMaxPlanTime{30};

// The client's deadline on the steady clock, at most kMaxPlanTime from now.
std::chrono::steady_clock::time_point SteadyDeadline(const grpc::ServerContextBase& ctx) {
  const auto now = std::chrono::steady_clock::now();
  const auto left = ctx.deadline() - std::chrono::system_clock::now();
  if (left >= kMaxPlanTime) return now + kMaxPlanTime;
  return now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(left);
}

// What a plan for the call of `ctx` polls: the client's deadline (at most kMaxPlanTime away)
// and `flag`, which the call's reactor sets when the call ends early.
Termination RpcTermination(const grpc::ServerContextBase& ctx, const CancelFlag& flag) {
  return Termination().WithDeadline(SteadyDeadline(ctx)).WithFlag(flag);
}

// Reads an item, answers it, writes the answer, reads the next: answers stay in order and
// at most one item is buffered per stream (backpressure for huge batches). When the daemon
// shuts down, the stream goes on while items keep coming and ends with the daemon's "shutting
// down" status once it is idle for RpcGate::kStreamLinger, or when the grace period ends (an
// idle open stream held the drain for the whole grace period, then ended with gRPC's generic
// UNAVAILABLE).
class PlanBatchReactor final
    : public grpc::ServerBidiReactor<v1::PlanBatchItem, v1::PlanBatchResult> {
 public:
  PlanBatchReactor(PlannerService& planner, grpc::CallbackServerContext* ctx)
      : planner_(planner), ctx_(ctx), last_active_(std::chrono::steady_clock::now()) {
    StartRead(&item_);
    sweep_token_ = planner_.gate().OnSweep([this](bool force) { Sweep(force); });
  }

  void OnReadDone(bool ok) override {
    std::unique_lock<std::mutex> lock(mu_);
    if (finished_) return;
    if (!ok) return FinishLocked(grpc::Status::OK);  // the client finished sending (or went away)
    if (forced_) return FinishLocked(ToGrpc(RpcGate::ClosedStatus()));
    if (ctx_->IsCancelled())
      return FinishLocked(grpc::Status(grpc::StatusCode::CANCELLED, "batch cancelled"));
    busy_ = true;
    lock.unlock();
    result_.Clear();
    result_.set_id(item_.id());
    // The answer may come from a planning thread; the next read waits for its write.
    planner_.PlanOne(
        item_.request(), RpcTermination(*ctx_, cancelled_), /*unbounded=*/true,
        [this](absl::StatusOr<v1::PlanResponse> plan) {
          if (plan.ok()) {
            *result_.mutable_plan() = *std::move(plan);
          } else {
            LogRpcError("PlanBatch item", plan.status());
            result_.mutable_error()->set_code(static_cast<int>(plan.status().code()));
            result_.mutable_error()->set_message(BoundMessage(plan.status().message()));
          }
          StartWrite(&result_);
        });
  }

  void OnWriteDone(bool ok) override {
    std::lock_guard<std::mutex> lock(mu_);
    busy_ = false;
    last_active_ = std::chrono::steady_clock::now();
    if (!ok) return FinishLocked(grpc::Status(grpc::StatusCode::CANCELLED, "stream closed"));
    if (forced_) return FinishLocked(ToGrpc(RpcGate::ClosedStatus()));
    StartRead(&item_);
  }

  // The client went away: the item being planned stops (the stream then ends).
  void OnCancel() override { cancelled_.Cancel(); }

  void OnDone() override {
    RpcGate& gate = planner_.gate();
    gate.Forget(sweep_token_);
    delete this;
    gate.Exit();
  }

 private:
  void Sweep(bool force) {
    std::lock_guard<std::mutex> lock(mu_);
    const auto now = std::chrono::steady_clock::now();
    if (!swept_) last_active_ = std::max(last_active_, now);  // the linger starts at the close
    swept_ = true;
    forced_ = forced_ || force;
    const bool idle = now - last_active_ >= RpcGate::kStreamLinger;
    if (!busy_ && (forced_ || idle)) FinishLocked(ToGrpc(RpcGate::ClosedStatus()));
  }

  void FinishLocked(grpc::Status status) {
    if (finished_) return;
    finished_ = true;
    Finish(std::move(status));
  }

  PlannerService& planner_;
  grpc::CallbackServerContext* ctx_;
  CancelFlag cancelled_;
  v1::PlanBatchItem item_;
  v1::PlanBatchResult result_;
  std::mutex mu_;
  bool busy_ = false;    // an item is being answered or written
  bool swept_ = false;   // the daemon is shutting down
  bool forced_ = false;  // the grace period is over: end after the item in flight
  bool finished_ = false;
  std::chrono::steady_clock::time_point last_active_;
  int sweep_token_ = -1;
};

// A batch refused at the door (the server is draining).
class RefusedBatch final : public grpc::ServerBidiReactor<v1::PlanBatchItem, v1::PlanBatchResult> {
 public:
  RefusedBatch() { Finish(ToGrpc(RpcGate::ClosedStatus())); }
  void OnDone() override { delete this; }
};

}  // namespace

namespace {

// User text the planners quote in their answers, bounded before it reaches them: names of
// poses and joints are short (robot::kMaxNameBytes), so longer ones are refused here.
absl::Status ValidateQueryText(const v1::PlanRequest& request) {
  if (request.query_case() != v1::PlanRequest::kRecovery) return absl::OkStatus();
  const v1::RecoveryQuery& q = request.recovery();
  if (q.has_start_named() && q.start_named().size() > robot::kMaxNameBytes) {
    return absl::InvalidArgumentError(
        fmt::format("recovery.start_named must be at most {} bytes, got {}", robot::kMaxNameBytes,
                    Quote(q.start_named())));
  }
  for (const auto& [joint, limit] : q.torque_limits()) {
    if (joint.size() > robot::kMaxNameBytes) {
      return absl::InvalidArgumentError(
          fmt::format("recovery.torque_limits: a joint name is at most {} bytes, got {}",
                      robot::kMaxNameBytes, Quote(joint)));
    }
  }
  return absl::OkStatus();
}

}  // namespace

void PlannerService::PlanOne(const v1::PlanRequest& request, const Termination& stop,
                             bool unbounded, Done done) {
  // `done` is called outside every try: what throws is the planning, never the answer.
  using Answer = absl::StatusOr<v1::PlanResponse>;
  auto error = [](absl::Status status) {
    return absl::StatusOr<std::shared_ptr<const LoadedMap>>(status);
  };
  absl::StatusOr<std::shared_ptr<const LoadedMap>> map = CatchAll(
      "Plan",
      [&] {
        if (absl::Status name = ValidateName("map", request.map()); !name.ok()) return error(name);
        if (absl::Status text = ValidateQueryText(request); !text.ok()) return error(text);
        return maps_.Acquire(request.map());
      },
      error);
  if (!map.ok()) return done(map.status());
  auto plan = [this, map = *map, &request, stop] {
    return CatchAll(
        "Plan", [&] { return server::Plan(map->map, request, stop, growth_.HookFor(*map, stop)); },
        [](absl::Status status) { return Answer(status); });
  };
  if (!std::holds_alternative<RecoveryMap>((*map)->map)) return done(plan());
  auto job = [plan, done](absl::Status admitted) {
    if (!admitted.ok()) return done(admitted);
    done(plan());
  };
  absl::Status queued = pool_.Submit(std::move(job), stop, unbounded);
  if (!queued.ok()) done(queued);
}

grpc::ServerUnaryReactor* PlannerService::Plan(grpc::CallbackServerContext* ctx,
                                               const v1::PlanRequest* request,
                                               v1::PlanResponse* response) {
  auto* reactor = new UnaryReactor(gate_);
  if (!reactor->entered()) {
    reactor->Finish(ToGrpc(RpcGate::ClosedStatus()));
    return reactor;
  }
  // The reactor holds the gate until the answer is sent, wherever it is computed.
  PlanOne(*request, RpcTermination(*ctx, reactor->flag()), /*unbounded=*/false,
          [reactor, response](absl::StatusOr<v1::PlanResponse> plan) {
            if (plan.ok()) {
              *response = *std::move(plan);
              reactor->Finish(grpc::Status::OK);
            } else {
              LogRpcError("Plan", plan.status());
              reactor->Finish(ToGrpc(plan.status()));
            }
          });
  return reactor;
}

grpc::ServerUnaryReactor* PlannerService::Simulate(grpc::CallbackServerContext* ctx,
                                                   const v1::SimulateRequest* request,
                                                   v1::SimulateResponse* response) {
  auto* reactor = new UnaryReactor(gate_);
  if (!reactor->entered()) {
    reactor->Finish(ToGrpc(RpcGate::ClosedStatus()));
    return reactor;
  }
  auto finish = [reactor](const absl::Status& status) {
    if (!status.ok()) LogRpcError("Simulate", status);
    reactor->Finish(ToGrpc(status));
  };
  if (absl::Status name = ValidateName("map", request->map()); !name.ok()) {
    finish(name);
    return reactor;
  }
  absl::StatusOr<std::shared_ptr<const LoadedMap>> map = maps_.Acquire(request->map());
  if (!map.ok()) {
    finish(map.status());
    return reactor;
  }
  if (!std::holds_alternative<RecoveryMap>((*map)->map)) {
    finish(absl::InvalidArgumentError("map '" + request->map() +
                                      "' is not a recovery map: only recovery plans are replayed"));
    return reactor;
  }
  const Termination stop = RpcTermination(*ctx, reactor->flag());
  auto job = [map = *map, request, response, finish, stop](absl::Status admitted) {
    if (!admitted.ok()) return finish(admitted);
    absl::StatusOr<v1::Simulation> simulation =
        SimulatePlan(std::get<RecoveryMap>(map->map), request->plan(), stop);
    if (simulation.ok()) *response->mutable_simulation() = *std::move(simulation);
    finish(simulation.status());
  };
  absl::Status queued = pool_.Submit(std::move(job), stop, /*unbounded=*/false);
  if (!queued.ok()) finish(queued);
  return reactor;
}

grpc::ServerBidiReactor<v1::PlanBatchItem, v1::PlanBatchResult>* PlannerService::PlanBatch(
    grpc::CallbackServerContext* ctx) {
  if (!gate_.Enter()) return new RefusedBatch();
  return new PlanBatchReactor(*this, ctx);
}

}  // namespace foothold::server
