// The frame every unary RPC handler shares: the call enters the gate (UNAVAILABLE once the
// daemon is stopping), an exception from the body becomes a status (guard.h), and the status is
// logged (rpc_log.h) and sent. The handler's own work is the body, which returns its status.
#ifndef FOOTHOLD_SERVER_UNARY_RPC_H_
#define FOOTHOLD_SERVER_UNARY_RPC_H_

#include <grpcpp/grpcpp.h>

#include <string_view>

#include "absl/status/status.h"
#include "server/guard.h"
#include "server/rpc_gate.h"
#include "server/rpc_log.h"
#include "server/status.h"

namespace foothold::server {

// Logs `status` (when not OK) and finishes the call with it.
inline grpc::ServerUnaryReactor* FinishUnary(grpc::CallbackServerContext* ctx, std::string_view rpc,
                                             const absl::Status& status) {
  LogRpcError(rpc, status);
  grpc::ServerUnaryReactor* reactor = ctx->DefaultReactor();
  reactor->Finish(ToGrpc(status));
  return reactor;
}

// body() -> absl::Status runs inside the gate; the call is finished with what it returns. The
// gate is held until the call is finished, so a stopping daemon waits for the answer.
template <typename Body>
grpc::ServerUnaryReactor* ServeUnary(grpc::CallbackServerContext* ctx, std::string_view rpc,
                                     RpcGate& gate, Body&& body) {
  return CatchAll(
      rpc,
      [&]() -> grpc::ServerUnaryReactor* {
        GatePass pass(gate);
        if (!pass.entered()) return FinishUnary(ctx, rpc, RpcGate::ClosedStatus());
        return FinishUnary(ctx, rpc, body());
      },
      [&](const absl::Status& error) { return FinishUnary(ctx, rpc, error); });
}

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_UNARY_RPC_H_
