// A request whose bytes do not parse (a proto3 string that is not UTF-8, malformed bytes)
// never reaches our handlers: gRPC answers it UNIMPLEMENTED with an empty message, as it does
// a handler that threw (issue 15). This interceptor rewrites that answer for foothold.v1
// methods: INVALID_ARGUMENT naming the method when the request did not decode, else INTERNAL
// (our handlers catch their exceptions, so this is a last resort), with a log line.
#ifndef FOOTHOLD_SERVER_UNDECODABLE_H_
#define FOOTHOLD_SERVER_UNDECODABLE_H_

#include <grpcpp/support/server_interceptor.h>

namespace foothold::server {

class UndecodableRequestFactory final
    : public grpc::experimental::ServerInterceptorFactoryInterface {
 public:
  grpc::experimental::Interceptor* CreateServerInterceptor(
      grpc::experimental::ServerRpcInfo* info) override;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_UNDECODABLE_H_
