// Exceptions never leave an RPC handler: gRPC turns one escaping a callback handler into
// UNIMPLEMENTED with an empty message (issue 15). CatchAll runs a handler's body and turns an
// exception into INTERNAL naming the RPC and the exception, which the handler then answers
// and logs like any other error.
#ifndef FOOTHOLD_SERVER_GUARD_H_
#define FOOTHOLD_SERVER_GUARD_H_

#include <fmt/format.h>

#include <exception>
#include <new>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "text/quote.h"

namespace foothold::server {

inline absl::Status InternalFromException(std::string_view rpc, std::string_view what) {
  return absl::InternalError(fmt::format(
      "{} failed inside footholdd: {} (logged; please report it)", rpc, BoundMessage(what, 512)));
}

// body(), or on_error(INTERNAL ...) if it throws. on_error must not throw.
template <typename Body, typename OnError>
auto CatchAll(std::string_view rpc, Body&& body, OnError&& on_error) -> decltype(body()) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return on_error(absl::ResourceExhaustedError(
        fmt::format("{}: out of memory inside footholdd (logged)", rpc)));
  } catch (const std::exception& e) {
    return on_error(InternalFromException(rpc, e.what()));
  } catch (...) {
    return on_error(InternalFromException(rpc, "an exception of unknown type"));
  }
}

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_GUARD_H_
