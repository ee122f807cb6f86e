// footholdd assembled: store, map manager, the three services, health and reflection, bound
// to its address. Shutdown drains: health goes NOT_SERVING, builds are cancelled (and
// recorded as cancelled), running RPCs get the grace period, then the store is closed.
#ifndef FOOTHOLD_SERVER_DAEMON_H_
#define FOOTHOLD_SERVER_DAEMON_H_

#include <grpcpp/grpcpp.h>

#include <chrono>
#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "server/artifacts_service.h"
#include "server/config.h"
#include "server/db_lock.h"
#include "server/maps_service.h"
#include "server/metrics.h"
#include "server/plan_pool.h"
#include "server/planner_service.h"
#include "server/registry_service.h"
#include "server/rpc_gate.h"
#include "storage/store.h"

namespace foothold::server {

class Daemon {
 public:
  static absl::StatusOr<std::unique_ptr<Daemon>> Start(const Config& config);
  ~Daemon();

  // HOST:PORT actually bound (the port resolved when 0 was asked for).
  const std::string& address() const { return address_; }
  void Shutdown(std::chrono::milliseconds grace);

 private:
  Daemon() = default;
  // Start's steps, in order; each leaves the daemon half built on error (then destroyed).
  absl::Status OpenStore(const Config& config);  // token, lock, SQLite file
  absl::Status RegisterDefaultInputs(const Config& config);
  absl::Status StartServices(const Config& config);  // map manager, services, pools, metrics
  absl::Status Listen(const Config& config);         // gRPC server bound and serving
  void LogServing(const Config& config) const;

  std::unique_ptr<DbLock> lock_;  // first in, last out: held while the store is open
  std::unique_ptr<storage::Store> store_;
  std::unique_ptr<MapManager> maps_;
  // After maps_ (gone first: its collector reads maps_), before server_ (its interceptor).
  std::unique_ptr<Metrics> metrics_;
  RpcGate gate_;
  Authorizer auth_;
  std::unique_ptr<RegistryService> registry_service_;
  std::unique_ptr<MapsService> maps_service_;
  std::unique_ptr<ArtifactsService> artifacts_service_;
  // Outlives the plan pool, whose plans grow maps through it.
  std::unique_ptr<MapGrowth> growth_;
  // Outlives the server (declared before it): Shutdown's Wait needs queued plans answered.
  std::unique_ptr<PlanPool> plan_pool_;
  std::unique_ptr<PlannerService> planner_service_;
  std::unique_ptr<grpc::Server> server_;
  std::string address_;
  int plan_threads_ = 0;
  bool stopped_ = false;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_DAEMON_H_
