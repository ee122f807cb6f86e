// One log line per RPC that ends in an error (codes that are the caller's fault at info
// level: they are answers, not faults of the server).
#ifndef FOOTHOLD_SERVER_RPC_LOG_H_
#define FOOTHOLD_SERVER_RPC_LOG_H_

#include <spdlog/spdlog.h>

#include <string_view>

#include "absl/status/status.h"
#include "server/fmt_absl.h"
#include "text/quote.h"

namespace foothold::server {

inline void LogRpcError(std::string_view rpc, const absl::Status& status) {
  if (status.ok()) return;
  switch (status.code()) {
    case absl::StatusCode::kInternal:
    case absl::StatusCode::kDataLoss:
    case absl::StatusCode::kUnknown:
      spdlog::error("rpc {}: {}: {}", rpc, absl::StatusCodeToString(status.code()),
                    BoundMessage(status.message()));
      break;
    default:
      spdlog::info("rpc {}: {}: {}", rpc, absl::StatusCodeToString(status.code()),
                   BoundMessage(status.message()));
  }
}

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_RPC_LOG_H_
