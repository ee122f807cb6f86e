// absl::Status inside, grpc::Status at the edge. The code numbering is the same (both follow
// google.rpc.Code), so the conversion keeps the code and the message.
#ifndef FOOTHOLD_SERVER_STATUS_H_
#define FOOTHOLD_SERVER_STATUS_H_

#include <grpcpp/support/status.h>

#include <string>

#include "absl/status/status.h"
#include "server/fmt_absl.h"
#include "text/quote.h"

namespace foothold::server {

// The message is bounded (text/quote.h): it travels in trailing metadata, which gRPC
// limits to 8 KiB ("received initial metadata size exceeds limit" otherwise).
inline grpc::Status ToGrpc(const absl::Status& status) {
  if (status.ok()) return grpc::Status::OK;
  return grpc::Status(static_cast<grpc::StatusCode>(status.code()), BoundMessage(status.message()));
}

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_STATUS_H_
