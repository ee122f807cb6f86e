// The frame every unary RPC handler shares: the call enters the gate (UNAVAILABLE once the
// daemon is stopping) until gRPC is done with it (unary_reactor.h), an exception from the body
// becomes a status (guard.h), and the status is logged (rpc_log.h) and sent. The handler's own
// work is the body, which returns its status.
#ifndef FOOTHOLD_SERVER_UNARY_RPC_H_
#define FOOTHOLD_SERVER_UNARY_RPC_H_

#include <grpcpp/grpcpp.h>

#include <string_view>

#include "absl/status/status.h"
#include "server/guard.h"
#include "server/rpc_gate.h"
#include "server/rpc_log.h"
#include "server/status.h"
#include "server/unary_reactor.h"

namespace foothold::server {

// Logs `status` (when not OK) and finishes the call of `reactor` with it.
inline grpc::ServerUnaryReactor* FinishUnary(UnaryReactor* reactor, std::string_view rpc,
                                             const absl::Status& status) {
  LogRpcError(rpc, status);
  reactor->Finish(ToGrpc(status));
  return reactor;
}

// body() -> absl::Status runs inside the gate; the call is finished with what it returns. The
// gate is held until gRPC is done with the call, so a stopping daemon waits for the answer.
template <typename Body>
grpc::ServerUnaryReactor* ServeUnary(std::string_view rpc, RpcGate& gate, Body&& body) {
  auto* reactor = new UnaryReactor(gate);
  if (!reactor->entered()) return FinishUnary(reactor, rpc, RpcGate::ClosedStatus());
  return FinishUnary(reactor, rpc,
                     CatchAll(rpc, body, [](const absl::Status& error) { return error; }));
}

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_UNARY_RPC_H_
