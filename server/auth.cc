#include "server/auth.h"

#include <fmt/format.h>

namespace foothold::server {
namespace {

// Compares without an early exit, so the time taken does not tell how much of a guess was
// right (only whether its length was).
bool SameSecret(std::string_view guess, std::string_view secret) {
  if (guess.size() != secret.size() || secret.empty()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < secret.size(); ++i) {
    diff |= static_cast<unsigned char>(guess[i] ^ secret[i]);
  }
  return diff == 0;
}

}  // namespace

absl::Status Authorizer::Check(const grpc::CallbackServerContext& ctx, std::string_view rpc) const {
  if (read_only_) {
    return absl::FailedPreconditionError(fmt::format(
        "{} changes state, and this footholdd serves a read-only database (--read-only)", rpc));
  }
  if (token_.empty()) return absl::OkStatus();
  const auto& metadata = ctx.client_metadata();
  auto it = metadata.find("authorization");
  if (it != metadata.end()) {
    const std::string_view value(it->second.data(), it->second.size());
    constexpr std::string_view kBearer = "Bearer ";
    if (value.substr(0, kBearer.size()) == kBearer &&
        SameSecret(value.substr(kBearer.size()), token_)) {
      return absl::OkStatus();
    }
    return absl::UnauthenticatedError(fmt::format("{}: the token is wrong", rpc));
  }
  return absl::UnauthenticatedError(fmt::format(
      "{} changes state and this footholdd requires a token (client: --token or FOOTHOLD_TOKEN)",
      rpc));
}

}  // namespace foothold::server
