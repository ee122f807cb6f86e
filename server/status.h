// absl::Status inside, grpc::Status at the edge. The code numbering is the same (both follow
// google.rpc.Code), so the conversion keeps the code and the message.
#ifndef FOOTHOLD_SERVER_STATUS_H_
#define FOOTHOLD_SERVER_STATUS_H_

#include <string>

#include <grpcpp/support/status.h>

#include "server/fmt_absl.h"
#include "absl/status/status.h"

namespace foothold::server {

inline grpc::Status ToGrpc(const absl::Status& status) {
  if (status.ok()) return grpc::Status::OK;
  return grpc::Status(static_cast<grpc::StatusCode>(status.code()),
                      std::string(status.message()));
}

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_STATUS_H_
