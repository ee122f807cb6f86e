// foothold::Client: the C++ client library for footholdd. A thin layer over the generated
// foothold.v1 stubs that adds per-call deadlines, retries on UNAVAILABLE (with exponential
// backoff) and absl::Status results carrying the server's code and message.
//
//   auto client = foothold::Client::Connect("127.0.0.1:50051");
//   auto plan = (*client)->PlanKStep("room", {1.0, 1.0}, {1.0, 0.3});
//
// Thread-safe: one Client can be shared by many threads (gRPC channels are).
#ifndef FOOTHOLD_CLIENT_CLIENT_H_
#define FOOTHOLD_CLIENT_CLIENT_H_

#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "foothold/v1/artifacts.grpc.pb.h"
#include "foothold/v1/maps.grpc.pb.h"
#include "foothold/v1/planner.grpc.pb.h"
#include "foothold/v1/registry.grpc.pb.h"
#include "grpc/health/v1/health.grpc.pb.h"

namespace foothold {

struct ClientOptions {
  // Deadline of each unary call (each attempt of it). Builds have none unless set per call.
  std::chrono::milliseconds timeout{10000};
  // Attempts for a call that fails with UNAVAILABLE (the server restarting, not yet up), and
  // for a call that changes nothing (a plan, a replay, a read) that the server cancelled: gRPC
  // ends a call its stopping server had received but not yet handed to a handler with
  // CANCELLED (grpc/grpc#41785). This client never cancels its own unary calls; when the
  // last attempt is still cancelled, the call fails with UNAVAILABLE.
  int max_attempts = 4;
  std::chrono::milliseconds initial_backoff{100};
  // Sent with every call (`authorization: Bearer ...`) when not empty: a footholdd started with
  // --token-file wants it for calls that change state.
  std::string token;
  // PEM root certificates to trust: when not empty the channel uses TLS.
  std::string tls_root_pem;
  // Own TCP connection instead of gRPC's shared subchannel pool (load tests: one per client).
  bool own_connection = false;
  // How calls spread over the addresses a target resolves to (`dns:///foothold:50051`,
  // `ipv4:127.0.0.1:50051,127.0.0.1:50052`): "round_robin" or "pick_first". With several
  // replicas a call that finds one unreachable is retried, and lands on another.
  std::string load_balancing = "round_robin";
};

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

// A bidirectional batch-planning stream: Send items (from any one thread), Receive results in
// order (from any one other thread), then CloseSend and Finish.
class PlanBatchStream {
 public:
  ~PlanBatchStream();
  bool Send(const v1::PlanBatchItem& item);
  void CloseSend();
  // False when the stream has no more results.
  bool Receive(v1::PlanBatchResult* result);
  absl::Status Finish();

 private:
  friend class Client;
  PlanBatchStream() = default;
  std::shared_ptr<const void> connection_;  // the channel, destroyed after the stream
  std::unique_ptr<grpc::ClientContext> context_;
  std::unique_ptr<grpc::ClientReaderWriter<v1::PlanBatchItem, v1::PlanBatchResult>> stream_;
  bool finished_ = false;
};

class Client {
 public:
  static absl::StatusOr<std::unique_ptr<Client>> Connect(const std::string& address,
                                                         ClientOptions options = {});
  ~Client();

  const std::string& address() const { return address_; }

  // OK when the server answers SERVING; Unavailable otherwise.
  absl::Status Health();

  absl::StatusOr<v1::AddSurfaceResponse> AddSurface(const std::string& json,
                                                    const std::string& name = "");
  absl::StatusOr<v1::Surface> GetSurface(const std::string& name);
  absl::StatusOr<std::vector<v1::Surface>> ListSurfaces();

  // A URDF and its contact sidecar (core/robot/urdf_import.h), named by the URDF.
  absl::StatusOr<v1::AddRobotResponse> AddRobot(const std::string& urdf,
                                                const std::string& contacts_json);
  absl::StatusOr<v1::Robot> GetRobot(const std::string& name);
  absl::StatusOr<std::vector<v1::Robot>> ListRobots();

  using BuildCallback = std::function<void(const v1::BuildMapEvent&)>;
  // Starts (or finds) a build and follows it to the end; `on_event` sees every update. The
  // result is the final event: map ready (or `existing`). A failed or cancelled build is its
  // error status. `timeout` bounds the wait, not the build (which goes on in the server).
  absl::StatusOr<v1::BuildMapEvent> BuildMap(
      const v1::BuildMapRequest& request, const BuildCallback& on_event = {},
      std::optional<std::chrono::milliseconds> timeout = std::nullopt);
  // The first event only: the build is accepted (or found) and keeps going in the server.
  absl::StatusOr<v1::BuildMapEvent> StartBuild(const v1::BuildMapRequest& request);
  absl::StatusOr<v1::BuildMapEvent> WatchMap(
      const std::string& name, const BuildCallback& on_event = {},
      std::optional<std::chrono::milliseconds> timeout = std::nullopt);
  absl::StatusOr<v1::MapRecord> GetMap(const std::string& name);
  absl::StatusOr<std::vector<v1::MapRecord>> ListMaps();
  absl::StatusOr<v1::ExportMapResponse> ExportMap(const std::string& name);
  absl::Status DeleteMap(const std::string& name);
  absl::StatusOr<v1::MapRecord> CancelBuild(const std::string& name);

  // A ready map as an artifact file's bytes (storage/artifact.h), and its content id.
  struct Artifact {
    std::string bytes;
    std::string content_id;
  };
  absl::StatusOr<Artifact> ExportArtifact(const std::string& name);
  // Imports an artifact's bytes under `name` ("" : the artifact's own name). Idempotent: the
  // same artifact again answers `existing`.
  absl::StatusOr<v1::ImportArtifactResponse> ImportArtifact(const std::string& bytes,
                                                            const std::string& name = "");

  absl::StatusOr<v1::PlanResponse> Plan(
      const v1::PlanRequest& request,
      std::optional<std::chrono::milliseconds> timeout = std::nullopt);
  // A recovery plan replayed in MuJoCo on the robot and ground of `map` (seconds of server CPU:
  // give a timeout that allows it).
  absl::StatusOr<v1::Simulation> Simulate(
      const std::string& map, const v1::RecoveryPlan& plan,
      std::optional<std::chrono::milliseconds> timeout = std::nullopt);
  // A K-step plan: start in free space, flying along direction.
  absl::StatusOr<v1::KStepPlan> PlanKStep(
      const std::string& map, Point2 start, Point2 direction,
      std::optional<std::chrono::milliseconds> timeout = std::nullopt);

  // Answers every item in order through `on_result`; per-item errors are results, the status
  // is about the stream itself.
  absl::Status PlanBatch(const std::vector<v1::PlanBatchItem>& items,
                         const std::function<void(const v1::PlanBatchResult&)>& on_result);
  std::unique_ptr<PlanBatchStream> OpenPlanBatch();

 private:
  struct Stubs;
  Client(std::string address, ClientOptions options, std::shared_ptr<const Stubs> stubs);
  static absl::StatusOr<std::shared_ptr<const Stubs>> Dial(const std::string& address,
                                                           const ClientOptions& options,
                                                           bool own_connection);
  std::shared_ptr<const Stubs> Current() const;
  // After UNAVAILABLE on `failed`: the next attempt goes over a fresh channel.
  void Reconnect(const Stubs* failed);

  void Prepare(grpc::ClientContext& ctx) const;
  // Which failures a call is tried again after.
  enum class RetryOn {
    kUnavailable,             // the server was not reached or refused the call: any call
    kUnavailableOrCancelled,  // and a CANCELLED this client did not ask for: calls that
                              // change nothing, so a second try cannot do anything twice
  };
  template <typename Call>
  absl::Status WithRetries(const Call& call, std::optional<std::chrono::milliseconds> timeout,
                           RetryOn retry_on = RetryOn::kUnavailable);
  absl::StatusOr<v1::BuildMapEvent> Follow(
      const std::function<std::unique_ptr<grpc::ClientReader<v1::BuildMapEvent>>(
          grpc::ClientContext*, const Stubs&)>& open,
      const BuildCallback& on_event, std::optional<std::chrono::milliseconds> timeout,
      bool first_only);

  std::string address_;
  ClientOptions options_;
  mutable std::mutex mu_;
  std::shared_ptr<const Stubs> stubs_;  // guarded by mu_
};

// HOST:PORT with a port in 1..65535 (or a unix: address): INVALID_ARGUMENT otherwise.
absl::Status CheckServerAddress(const std::string& address);

// grpc::Status to absl::Status (same code numbering).
absl::Status FromGrpc(const grpc::Status& status);

// "READY", "BUILDING", ...
std::string MapStateName(v1::MapState state);

}  // namespace foothold

#endif  // FOOTHOLD_CLIENT_CLIENT_H_
