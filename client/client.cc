#include "foothold/client.h"

#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <mutex>
#include <string>
#include <thread>

namespace foothold {
namespace {

void SetDeadline(grpc::ClientContext& ctx, std::chrono::milliseconds timeout) {
  ctx.set_deadline(std::chrono::system_clock::now() + timeout);
}

}  // namespace

absl::Status FromGrpc(const grpc::Status& status) {
  if (status.ok()) return absl::OkStatus();
  return absl::Status(static_cast<absl::StatusCode>(status.error_code()), status.error_message());
}

std::string MapStateName(v1::MapState state) {
  switch (state) {
    case v1::MAP_STATE_QUEUED:
      return "QUEUED";
    case v1::MAP_STATE_BUILDING:
      return "BUILDING";
    case v1::MAP_STATE_READY:
      return "READY";
    case v1::MAP_STATE_FAILED:
      return "FAILED";
    case v1::MAP_STATE_CANCELLED:
      return "CANCELLED";
    default:
      return "UNSPECIFIED";
  }
}

// A channel and its stubs; replaced whole when a call finds the server unreachable.
struct Client::Stubs {
  std::shared_ptr<grpc::Channel> channel;
  std::unique_ptr<grpc::health::v1::Health::Stub> health;
  std::unique_ptr<v1::Registry::Stub> registry;
  std::unique_ptr<v1::Maps::Stub> maps;
  std::unique_ptr<v1::Planner::Stub> planner;
  std::unique_ptr<v1::Artifacts::Stub> artifacts;
};

absl::StatusOr<std::shared_ptr<const Client::Stubs>> Client::Dial(const std::string& address,
                                                                  const ClientOptions& options,
                                                                  bool own_connection) {
  grpc::ChannelArguments args;
  // footholdd's limits, mirrored (docs/hardening.md "Limits"): answers up to 512 MiB, requests 16
  // MiB.
  args.SetMaxReceiveMessageSize(512 << 20);
  args.SetMaxSendMessageSize(16 << 20);
  if (own_connection) args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
  args.SetLoadBalancingPolicyName(options.load_balancing);
  // A replica that restarts is tried again within seconds, not gRPC's default two minutes.
  args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, 5000);
  std::shared_ptr<grpc::ChannelCredentials> credentials = grpc::InsecureChannelCredentials();
  if (!options.tls_root_pem.empty()) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = options.tls_root_pem;
    credentials = grpc::SslCredentials(ssl);
  }
  auto stubs = std::make_shared<Stubs>();
  stubs->channel = grpc::CreateCustomChannel(address, credentials, args);
  if (!stubs->channel) return absl::InvalidArgumentError("cannot create a channel to " + address);
  stubs->health = grpc::health::v1::Health::NewStub(stubs->channel);
  stubs->registry = v1::Registry::NewStub(stubs->channel);
  stubs->maps = v1::Maps::NewStub(stubs->channel);
  stubs->planner = v1::Planner::NewStub(stubs->channel);
  stubs->artifacts = v1::Artifacts::NewStub(stubs->channel);
  return std::shared_ptr<const Stubs>(std::move(stubs));
}

absl::Status CheckServerAddress(const std::string& address) {
  if (address.empty()) return absl::InvalidArgumentError("server address is empty");
  if (address.rfind("unix:", 0) == 0 || address.rfind("unix-abstract:", 0) == 0)
    return absl::OkStatus();
  const std::size_t colon = address.rfind(':');
  const std::size_t bracket = address.rfind(']');
  const std::string shown = address.size() <= 80 ? address : address.substr(0, 80) + "...";
  if (colon == std::string::npos || (bracket != std::string::npos && colon < bracket)) {
    return absl::InvalidArgumentError("server address '" + shown + "' must be HOST:PORT");
  }
  const std::string port = address.substr(colon + 1);
  // gRPC reads 99999 as 99999 mod 65536 and connects to another port.
  const bool digits = !port.empty() && port.size() <= 5 &&
                      port.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || std::stoi(port) < 1 || std::stoi(port) > 65535) {
    return absl::InvalidArgumentError("server address '" + shown +
                                      "': the port must be 1 to 65535");
  }
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<Client>> Client::Connect(const std::string& address,
                                                        ClientOptions options) {
  if (absl::Status valid = CheckServerAddress(address); !valid.ok()) return valid;
  if (options.max_attempts < 1) return absl::InvalidArgumentError("max_attempts must be >= 1");
  if (options.load_balancing != "round_robin" && options.load_balancing != "pick_first") {
    return absl::InvalidArgumentError("load balancing must be round_robin or pick_first, got '" +
                                      options.load_balancing + "'");
  }
  absl::StatusOr<std::shared_ptr<const Stubs>> stubs =
      Dial(address, options, options.own_connection);
  if (!stubs.ok()) return stubs.status();
  return std::unique_ptr<Client>(new Client(address, options, *std::move(stubs)));
}

Client::Client(std::string address, ClientOptions options, std::shared_ptr<const Stubs> stubs)
    : address_(std::move(address)), options_(options), stubs_(std::move(stubs)) {}

Client::~Client() = default;

std::shared_ptr<const Client::Stubs> Client::Current() const {
  std::lock_guard<std::mutex> lock(mu_);
  return stubs_;
}

void Client::Reconnect(const Stubs* failed) {
  // gRPC 1.51's pick_first can stay in TRANSIENT_FAILURE on a channel after the server comes
  // back (a fresh channel connects at once), so a call that found the server unreachable
  // retries on a fresh channel of its own subchannels. Concurrent callers replace it once.
  absl::StatusOr<std::shared_ptr<const Stubs>> fresh = Dial(address_, options_, true);
  if (!fresh.ok()) return;
  std::lock_guard<std::mutex> lock(mu_);
  if (stubs_.get() == failed) stubs_ = *std::move(fresh);
}

void Client::Prepare(grpc::ClientContext& ctx) const {
  if (!options_.token.empty()) ctx.AddMetadata("authorization", "Bearer " + options_.token);
}

template <typename Call>
absl::Status Client::WithRetries(const Call& call, std::optional<std::chrono::milliseconds> timeout,
                                 RetryOn retry_on) {
  auto retried = [retry_on](const grpc::Status& s) {
    return s.error_code() == grpc::StatusCode::UNAVAILABLE ||
           (retry_on == RetryOn::kUnavailableOrCancelled &&
            s.error_code() == grpc::StatusCode::CANCELLED);
  };
  std::chrono::milliseconds backoff = options_.initial_backoff;
  grpc::Status status;
  for (int attempt = 1;; ++attempt) {
    grpc::ClientContext ctx;
    Prepare(ctx);
    SetDeadline(ctx, timeout.value_or(options_.timeout));
    const std::shared_ptr<const Stubs> stubs = Current();
    status = call(ctx, *stubs);
    if (!retried(status) || attempt >= options_.max_attempts) break;
    Reconnect(stubs.get());
    std::this_thread::sleep_for(backoff);
    backoff *= 2;
  }
  if (status.error_code() == grpc::StatusCode::UNAVAILABLE) {
    return absl::UnavailableError("cannot reach footholdd at " + address_ + ": " +
                                  status.error_message());
  }
  // Still cancelled by the server on the last try: it was stopping, and nothing was done.
  if (retried(status)) {
    return absl::UnavailableError("footholdd at " + address_ +
                                  " was stopping and cancelled the call before answering");
  }
  if (status.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED) {
    return absl::DeadlineExceededError("footholdd at " + address_ +
                                       " did not answer before the deadline");
  }
  return FromGrpc(status);
}

absl::Status Client::Health() {
  grpc::health::v1::HealthCheckResponse response;
  absl::Status status = WithRetries(
      [&](grpc::ClientContext& ctx, const Stubs& s) {
        grpc::health::v1::HealthCheckRequest request;
        return s.health->Check(&ctx, request, &response);
      },
      std::nullopt, RetryOn::kUnavailableOrCancelled);
  if (!status.ok()) return status;
  if (response.status() != grpc::health::v1::HealthCheckResponse::SERVING) {
    return absl::UnavailableError("footholdd at " + address_ + " is not serving");
  }
  return absl::OkStatus();
}

absl::StatusOr<v1::AddSurfaceResponse> Client::AddSurface(const std::string& json,
                                                          const std::string& name) {
  v1::AddSurfaceRequest request;
  request.set_json(json);
  request.set_name(name);
  v1::AddSurfaceResponse response;
  absl::Status status =
      WithRetries([&](grpc::ClientContext& ctx,
                      const Stubs& s) { return s.registry->AddSurface(&ctx, request, &response); },
                  std::nullopt);
  if (!status.ok()) return status;
  return response;
}

absl::StatusOr<v1::Surface> Client::GetSurface(const std::string& name) {
  v1::GetSurfaceRequest request;
  request.set_name(name);
  v1::Surface response;
  absl::Status status =
      WithRetries([&](grpc::ClientContext& ctx,
                      const Stubs& s) { return s.registry->GetSurface(&ctx, request, &response); },
                  std::nullopt, RetryOn::kUnavailableOrCancelled);
  if (!status.ok()) return status;
  return response;
}

absl::StatusOr<std::vector<v1::Surface>> Client::ListSurfaces() {
  v1::ListSurfacesResponse response;
  absl::Status status = WithRetries(
      [&](grpc::ClientContext& ctx, const Stubs& s) {
        return s.registry->ListSurfaces(&ctx, v1::ListSurfacesRequest(), &response);
      },
      std::nullopt, RetryOn::kUnavailableOrCancelled);
  if (!status.ok()) return status;
  return std::vector<v1::Surface>(response.surfaces().begin(), response.surfaces().end());
}

absl::StatusOr<v1::AddRobotResponse> Client::AddRobot(const std::string& urdf,
                                                      const std::string& contacts_json) {
  v1::AddRobotRequest request;
  request.set_urdf(urdf);
  request.set_contacts_json(contacts_json);
  v1::AddRobotResponse response;
  absl::Status status =
      WithRetries([&](grpc::ClientContext& ctx,
                      const Stubs& s) { return s.registry->AddRobot(&ctx, request, &response); },
                  std::nullopt);
  if (!status.ok()) return status;
  return response;
}

absl::StatusOr<v1::Robot> Client::GetRobot(const std::string& name) {
  v1::GetRobotRequest request;
  request.set_name(name);
  v1::Robot response;
  absl::Status status =
      WithRetries([&](grpc::ClientContext& ctx,
                      const Stubs& s) { return s.registry->GetRobot(&ctx, request, &response); },
                  std::nullopt, RetryOn::kUnavailableOrCancelled);
  if (!status.ok()) return status;
  return response;
}

absl::StatusOr<std::vector<v1::Robot>> Client::ListRobots() {
  v1::ListRobotsResponse response;
  absl::Status status = WithRetries(
      [&](grpc::ClientContext& ctx, const Stubs& s) {
        return s.registry->ListRobots(&ctx, v1::ListRobotsRequest(), &response);
      },
      std::nullopt, RetryOn::kUnavailableOrCancelled);
  if (!status.ok()) return status;
  return std::vector<v1::Robot>(response.robots().begin(), response.robots().end());
}

absl::StatusOr<v1::BuildMapEvent> Client::Follow(
    const std::function<std::unique_ptr<grpc::ClientReader<v1::BuildMapEvent>>(grpc::ClientContext*,
                                                                               const Stubs&)>& open,
    const BuildCallback& on_event, std::optional<std::chrono::milliseconds> timeout,
    bool first_only) {
  std::chrono::milliseconds backoff = options_.initial_backoff;
  for (int attempt = 1;; ++attempt) {
    grpc::ClientContext ctx;
    Prepare(ctx);
    if (timeout) SetDeadline(ctx, *timeout);
    if (first_only) SetDeadline(ctx, timeout.value_or(options_.timeout));
    const std::shared_ptr<const Stubs> stubs = Current();
    std::unique_ptr<grpc::ClientReader<v1::BuildMapEvent>> reader = open(&ctx, *stubs);
    v1::BuildMapEvent event;
    std::optional<v1::BuildMapEvent> last;
    while (reader->Read(&event)) {
      if (on_event) on_event(event);
      last = event;
      if (first_only) {
        ctx.TryCancel();
        break;
      }
    }
    grpc::Status status = reader->Finish();
    if (first_only && last) return *last;
    // Only a stream that never got through is retried; a broken one reports its status.
    if (status.error_code() == grpc::StatusCode::UNAVAILABLE && !last &&
        attempt < options_.max_attempts) {
      Reconnect(stubs.get());
      std::this_thread::sleep_for(backoff);
      backoff *= 2;
      continue;
    }
    if (!status.ok()) {
      if (status.error_code() == grpc::StatusCode::UNAVAILABLE) {
        return absl::UnavailableError("cannot reach footholdd at " + address_ + ": " +
                                      status.error_message());
      }
      return FromGrpc(status);
    }
    if (!last) return absl::InternalError("the build stream ended without a record");
    return *last;
  }
}

absl::StatusOr<v1::BuildMapEvent> Client::BuildMap(
    const v1::BuildMapRequest& request, const BuildCallback& on_event,
    std::optional<std::chrono::milliseconds> timeout) {
  return Follow(
      [&](grpc::ClientContext* ctx, const Stubs& s) { return s.maps->BuildMap(ctx, request); },
      on_event, timeout, false);
}

absl::StatusOr<v1::BuildMapEvent> Client::StartBuild(const v1::BuildMapRequest& request) {
  return Follow(
      [&](grpc::ClientContext* ctx, const Stubs& s) { return s.maps->BuildMap(ctx, request); }, {},
      std::nullopt, true);
}

absl::StatusOr<v1::BuildMapEvent> Client::WatchMap(
    const std::string& name, const BuildCallback& on_event,
    std::optional<std::chrono::milliseconds> timeout) {
  v1::MapRef ref;
  ref.set_name(name);
  return Follow(
      [&](grpc::ClientContext* ctx, const Stubs& s) { return s.maps->WatchMap(ctx, ref); },
      on_event, timeout, false);
}

absl::StatusOr<v1::MapRecord> Client::GetMap(const std::string& name) {
  v1::MapRef ref;
  ref.set_name(name);
  v1::MapRecord response;
  absl::Status status =
      WithRetries([&](grpc::ClientContext& ctx,
                      const Stubs& s) { return s.maps->GetMap(&ctx, ref, &response); },
                  std::nullopt, RetryOn::kUnavailableOrCancelled);
  if (!status.ok()) return status;
  return response;
}

absl::StatusOr<std::vector<v1::MapRecord>> Client::ListMaps() {
  v1::ListMapsResponse response;
  absl::Status status = WithRetries(
      [&](grpc::ClientContext& ctx, const Stubs& s) {
        return s.maps->ListMaps(&ctx, v1::ListMapsRequest(), &response);
      },
      std::nullopt, RetryOn::kUnavailableOrCancelled);
  if (!status.ok()) return status;
  return std::vector<v1::MapRecord>(response.maps().begin(), response.maps().end());
}

absl::StatusOr<v1::ExportMapResponse> Client::ExportMap(const std::string& name) {
  v1::MapRef ref;
  ref.set_name(name);
  v1::ExportMapResponse response;
  absl::Status status =
      WithRetries([&](grpc::ClientContext& ctx,
                      const Stubs& s) { return s.maps->ExportMap(&ctx, ref, &response); },
                  std::nullopt, RetryOn::kUnavailableOrCancelled);
  if (!status.ok()) return status;
  return response;
}

absl::Status Client::DeleteMap(const std::string& name) {
  v1::MapRef ref;
  ref.set_name(name);
  v1::DeleteMapResponse response;
  return WithRetries([&](grpc::ClientContext& ctx,
                         const Stubs& s) { return s.maps->DeleteMap(&ctx, ref, &response); },
                     std::nullopt);
}

absl::StatusOr<v1::MapRecord> Client::CancelBuild(const std::string& name) {
  v1::MapRef ref;
  ref.set_name(name);
  v1::MapRecord response;
  absl::Status status =
      WithRetries([&](grpc::ClientContext& ctx,
                      const Stubs& s) { return s.maps->CancelBuild(&ctx, ref, &response); },
                  std::nullopt);
  if (!status.ok()) return status;
  return response;
}

absl::StatusOr<Client::Artifact> Client::ExportArtifact(const std::string& name) {
  v1::ExportArtifactRequest request;
  request.set_name(name);
  Artifact artifact;
  int64_t total = -1;
  absl::Status status = WithRetries(
      [&](grpc::ClientContext& ctx, const Stubs& s) {
        artifact.bytes.clear();
        std::unique_ptr<grpc::ClientReader<v1::ArtifactChunk>> reader =
            s.artifacts->ExportArtifact(&ctx, request);
        v1::ArtifactChunk chunk;
        for (bool first = true; reader->Read(&chunk); first = false) {
          if (first) {
            artifact.content_id = chunk.content_id();
            total = chunk.total_bytes();
          }
          artifact.bytes += chunk.data();
        }
        return reader->Finish();
      },
      std::nullopt, RetryOn::kUnavailableOrCancelled);
  if (!status.ok()) return status;
  if (total != static_cast<int64_t>(artifact.bytes.size())) {
    return absl::DataLossError("the export of map '" + name + "' arrived with " +
                               std::to_string(artifact.bytes.size()) + " of " +
                               std::to_string(total) + " bytes");
  }
  return artifact;
}

absl::StatusOr<v1::ImportArtifactResponse> Client::ImportArtifact(const std::string& bytes,
                                                                  const std::string& name) {
  constexpr std::size_t kChunk = std::size_t{1} << 20;
  v1::ImportArtifactResponse response;
  absl::Status status = WithRetries(
      [&](grpc::ClientContext& ctx, const Stubs& s) {
        std::unique_ptr<grpc::ClientWriter<v1::ImportArtifactChunk>> writer =
            s.artifacts->ImportArtifact(&ctx, &response);
        v1::ImportArtifactChunk chunk;
        chunk.set_name(name);
        for (std::size_t off = 0; off < bytes.size() || off == 0; off += kChunk) {
          chunk.set_data(bytes.substr(off, kChunk));
          if (!writer->Write(chunk)) break;  // the server answered early: Finish says why
          chunk.clear_name();
          if (bytes.empty()) break;
        }
        writer->WritesDone();
        return writer->Finish();
      },
      std::chrono::milliseconds(std::max<long>(options_.timeout.count(), 120000)));
  if (!status.ok()) return status;
  return response;
}

absl::StatusOr<v1::PlanResponse> Client::Plan(const v1::PlanRequest& request,
                                              std::optional<std::chrono::milliseconds> timeout) {
  v1::PlanResponse response;
  absl::Status status =
      WithRetries([&](grpc::ClientContext& ctx,
                      const Stubs& s) { return s.planner->Plan(&ctx, request, &response); },
                  timeout, RetryOn::kUnavailableOrCancelled);
  if (!status.ok()) return status;
  return response;
}

absl::StatusOr<v1::Simulation> Client::Simulate(const std::string& map,
                                                const v1::RecoveryPlan& plan,
                                                std::optional<std::chrono::milliseconds> timeout) {
  v1::SimulateRequest request;
  request.set_map(map);
  *request.mutable_plan() = plan;
  v1::SimulateResponse response;
  absl::Status status =
      WithRetries([&](grpc::ClientContext& ctx,
                      const Stubs& s) { return s.planner->Simulate(&ctx, request, &response); },
                  timeout, RetryOn::kUnavailableOrCancelled);
  if (!status.ok()) return status;
  return response.simulation();
}

absl::StatusOr<v1::KStepPlan> Client::PlanKStep(const std::string& map, Point2 start,
                                                Point2 direction,
                                                std::optional<std::chrono::milliseconds> timeout) {
  v1::PlanRequest request;
  request.set_map(map);
  request.mutable_kstep()->mutable_start()->set_x(start.x);
  request.mutable_kstep()->mutable_start()->set_y(start.y);
  request.mutable_kstep()->mutable_direction()->set_x(direction.x);
  request.mutable_kstep()->mutable_direction()->set_y(direction.y);
  absl::StatusOr<v1::PlanResponse> response = Plan(request, timeout);
  if (!response.ok()) return response.status();
  if (!response->has_kstep()) {
    return absl::InternalError("the server answered a kstep query with another plan kind");
  }
  return response->kstep();
}

std::unique_ptr<PlanBatchStream> Client::OpenPlanBatch() {
  std::unique_ptr<PlanBatchStream> s(new PlanBatchStream());
  s->context_ = std::make_unique<grpc::ClientContext>();
  Prepare(*s->context_);
  std::shared_ptr<const Stubs> stubs = Current();
  s->stream_ = stubs->planner->PlanBatch(s->context_.get());
  s->connection_ = std::move(stubs);  // the channel outlives the stream
  return s;
}

absl::Status Client::PlanBatch(const std::vector<v1::PlanBatchItem>& items,
                               const std::function<void(const v1::PlanBatchResult&)>& on_result) {
  std::unique_ptr<PlanBatchStream> stream = OpenPlanBatch();
  std::thread writer([&] {
    for (const v1::PlanBatchItem& item : items) {
      if (!stream->Send(item)) break;
    }
    stream->CloseSend();
  });
  v1::PlanBatchResult result;
  while (stream->Receive(&result)) on_result(result);
  writer.join();
  return stream->Finish();
}

PlanBatchStream::~PlanBatchStream() {
  if (!finished_ && context_) {
    context_->TryCancel();
    (void)stream_->Finish();
  }
}

bool PlanBatchStream::Send(const v1::PlanBatchItem& item) { return stream_->Write(item); }
void PlanBatchStream::CloseSend() { stream_->WritesDone(); }
bool PlanBatchStream::Receive(v1::PlanBatchResult* result) { return stream_->Read(result); }

absl::Status PlanBatchStream::Finish() {
  finished_ = true;
  return FromGrpc(stream_->Finish());
}

}  // namespace foothold
