// The reactor of every unary call: it holds the daemon's gate from the call's start until gRPC
// is done with it (OnDone: the answer has gone to the transport, or the call is over), and it
// sets flag() when the call ends before its answer (the client cancelled or went away, its
// deadline passed, the server cancelled it), so the plan or replay it started stops and frees
// its planning thread.
//
// Why OnDone and not Finish: a draining daemon waits for its gate to go idle and then shuts the
// server down at once, which cancels every call gRPC still holds, so the gate counts a call
// until gRPC lets go of it (tests/server/drain_test.cc sends a large answer to a slow client
// during the drain). The calls gRPC had not yet handed to any handler are cancelled too, which
// no gate can see: the client library tries those again (grpc/grpc#41785).
#ifndef FOOTHOLD_SERVER_UNARY_REACTOR_H_
#define FOOTHOLD_SERVER_UNARY_REACTOR_H_

#include <grpcpp/grpcpp.h>

#include "core/common/termination.h"
#include "server/rpc_gate.h"

namespace foothold::server {

class UnaryReactor final : public grpc::ServerUnaryReactor {
 public:
  // Enters `gate` (which must outlive the call); entered() says whether it was open. The
  // reactor deletes itself when the call is done.
  explicit UnaryReactor(RpcGate& gate) : gate_(gate), entered_(gate.Enter()) {}

  bool entered() const { return entered_; }
  const CancelFlag& flag() const { return flag_; }

  void OnCancel() override { flag_.Cancel(); }
  void OnDone() override {
    RpcGate& gate = gate_;
    const bool entered = entered_;
    delete this;
    if (entered) gate.Exit();
  }

 private:
  RpcGate& gate_;
  const bool entered_;
  CancelFlag flag_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_UNARY_REACTOR_H_
