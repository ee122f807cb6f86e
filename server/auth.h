// The gate of the RPCs that change state: refused on a read-only daemon; an optional shared-token
// check (register a surface, build, delete or cancel a map). Reads (health, list, show, export,
// plan) stay open. The token is sent as `authorization: Bearer <token>` metadata; it guards a
// loopback or trusted network, it is no substitute for TLS on an open one.
#ifndef FOOTHOLD_SERVER_AUTH_H_
#define FOOTHOLD_SERVER_AUTH_H_

#include <grpcpp/grpcpp.h>

#include <string>
#include <string_view>

#include "absl/status/status.h"

namespace foothold::server {

class Authorizer {
 public:
  // An empty token disables the check.
  explicit Authorizer(std::string token = "") : token_(std::move(token)) {}

  bool enabled() const { return !token_.empty(); }
  // A read-only daemon (--read-only) refuses every state-changing call, FAILED_PRECONDITION.
  void set_read_only(bool read_only) { read_only_ = read_only; }
  bool read_only() const { return read_only_; }
  absl::Status Check(const grpc::CallbackServerContext& ctx, std::string_view rpc) const;

 private:
  std::string token_;
  bool read_only_ = false;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_AUTH_H_
