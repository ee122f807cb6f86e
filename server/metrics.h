// footholdd --metrics-listen: Prometheus metrics over HTTP (prometheus-cpp's exposer, text
// format at /metrics). Plans are counted by a server interceptor on Planner/Plan, so no
// handler knows about metrics: by kind and outcome (planned, no_path, or the gRPC code's
// name), with a latency histogram per kind. The map cache and the build queue are read when
// scraped; builds report their kind, outcome and seconds through MapManager's observer.
#ifndef FOOTHOLD_SERVER_METRICS_H_
#define FOOTHOLD_SERVER_METRICS_H_

#include <grpcpp/support/server_interceptor.h>

#include <memory>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "server/map_manager.h"

namespace prometheus {
class Collectable;
class Exposer;
class Registry;
template <typename T>
class Family;
class Counter;
class Histogram;
}  // namespace prometheus

namespace foothold::server {

class Metrics {
 public:
  // Serves on `listen` (HOST:PORT; port 0 picks one). `maps` must outlive this.
  static absl::StatusOr<std::unique_ptr<Metrics>> Start(const std::string& listen,
                                                        MapManager& maps);
  ~Metrics();

  // HOST:PORT actually bound.
  const std::string& address() const { return address_; }

  void ObservePlan(std::string_view kind, std::string_view outcome, double seconds);
  void ObserveBuild(std::string_view kind, std::string_view outcome, double seconds);

  // The interceptor that counts Planner/Plan calls into this.
  std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface> PlanInterceptor();

 private:
  Metrics() = default;

  std::shared_ptr<prometheus::Registry> registry_;
  std::unique_ptr<prometheus::Exposer> exposer_;
  std::shared_ptr<prometheus::Collectable> state_;
  prometheus::Family<prometheus::Counter>* plans_ = nullptr;
  prometheus::Family<prometheus::Histogram>* plan_seconds_ = nullptr;
  prometheus::Family<prometheus::Counter>* builds_ = nullptr;
  prometheus::Family<prometheus::Histogram>* build_seconds_ = nullptr;
  std::string address_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_METRICS_H_
