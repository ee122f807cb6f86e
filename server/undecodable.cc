#include "server/undecodable.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <string>
#include <string_view>

namespace foothold::server {
namespace {

using grpc::experimental::InterceptionHookPoints;

class UndecodableRequest final : public grpc::experimental::Interceptor {
 public:
  explicit UndecodableRequest(grpc::experimental::ServerRpcInfo* info)
      : method_(info->method()),
        // The first message of a unary or server-streaming call is the request; a null one
        // there means it did not decode (for the other kinds it can mean the stream ended).
        single_request_(info->type() == grpc::experimental::ServerRpcInfo::Type::UNARY ||
                        info->type() == grpc::experimental::ServerRpcInfo::Type::SERVER_STREAMING) {
  }

  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(InterceptionHookPoints::POST_RECV_MESSAGE) &&
        single_request_ && methods->GetRecvMessage() == nullptr) {
      undecodable_ = true;
    }
    if (methods->QueryInterceptionHookPoint(InterceptionHookPoints::PRE_SEND_STATUS)) {
      const grpc::Status status = methods->GetSendStatus();
      if (status.error_code() == grpc::StatusCode::UNIMPLEMENTED &&
          status.error_message().empty() && method_.rfind("/foothold.v1.", 0) == 0) {
        methods->ModifySendStatus(Rewrite());
      }
    }
    methods->Proceed();
  }

 private:
  grpc::Status Rewrite() const {
    if (undecodable_) {
      spdlog::info("rpc {}: INVALID_ARGUMENT: the request did not decode", method_);
      return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                          fmt::format("{}: the request is not a valid message (its bytes do not "
                                      "parse; every string field must be UTF-8)",
                                      method_));
    }
    spdlog::error("rpc {}: INTERNAL: the handler failed without an answer", method_);
    return grpc::Status(
        grpc::StatusCode::INTERNAL,
        fmt::format("{} failed inside footholdd (logged; please report it)", method_));
  }

  const std::string method_;
  const bool single_request_;
  bool undecodable_ = false;
};

}  // namespace

grpc::experimental::Interceptor* UndecodableRequestFactory::CreateServerInterceptor(
    grpc::experimental::ServerRpcInfo* info) {
  return new UndecodableRequest(info);
}

}  // namespace foothold::server
