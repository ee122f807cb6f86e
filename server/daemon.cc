#include "server/daemon.h"

#include <fmt/format.h>
#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include "server/fmt_absl.h"
#include "server/robots.h"
#include "server/undecodable.h"
#include "text/quote.h"

namespace foothold::server {
namespace {

constexpr int kMaxRequestBytes = 16 << 20;
constexpr int kMaxResponseBytes = 512 << 20;
// How long ended streams keep their connections at shutdown, for the clients to read their
// status (Daemon::Shutdown): several round trips on any network a daemon serves.
constexpr std::chrono::milliseconds kStatusLinger{200};

absl::StatusOr<std::string> ReadAll(const std::string& what, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::FailedPreconditionError(fmt::format("cannot read {} {}", what, path));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Plaintext unless a certificate and key are configured.
absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> Credentials(const Config& config) {
  if (config.tls_cert.empty()) return grpc::InsecureServerCredentials();
  absl::StatusOr<std::string> cert = ReadAll("TLS certificate", config.tls_cert);
  if (!cert.ok()) return cert.status();
  absl::StatusOr<std::string> key = ReadAll("TLS key", config.tls_key);
  if (!key.ok()) return key.status();
  grpc::SslServerCredentialsOptions options;
  options.pem_key_cert_pairs.push_back({*key, *cert});
  return grpc::SslServerCredentials(options);
}

// The first line of the file, trimmed; it must not be empty. A file others can read is
// warned about: the token is what guards every state-changing call.
absl::StatusOr<std::string> ReadToken(const std::string& path) {
  std::error_code ec;
  using std::filesystem::perms;
  const perms mode = std::filesystem::status(path, ec).permissions();
  if (!ec && (mode & (perms::group_read | perms::others_read)) != perms::none) {
    spdlog::warn("token file {} can be read by other users (mode {:o}); chmod 600 it", path,
                 static_cast<unsigned>(mode) & 0777);
  }
  std::ifstream in(path);
  std::string token;
  if (!in || !std::getline(in, token)) {
    return absl::FailedPreconditionError(fmt::format("cannot read token file {}", path));
  }
  while (!token.empty() && std::isspace(static_cast<unsigned char>(token.back()))) token.pop_back();
  while (!token.empty() && std::isspace(static_cast<unsigned char>(token.front())))
    token.erase(0, 1);
  if (token.empty())
    return absl::FailedPreconditionError(fmt::format("token file {} is empty", path));
  return token;
}

// The database is a regular file (or not there yet) in a directory: `--db /dev/null` made
// SQLite and the lock create files in /dev.
absl::Status CheckDbPath(const std::string& db) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(db, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    return absl::InvalidArgumentError(fmt::format(
        "--db {} is not a regular file; give the path of a database file (created if missing)",
        QuoteText(db)));
  }
  const std::filesystem::path parent = std::filesystem::path(db).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec)) {
    return absl::InvalidArgumentError(
        fmt::format("--db {}: {} is not a directory", QuoteText(db), QuoteText(parent.string())));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::unique_ptr<Daemon>> Daemon::Start(const Config& config) {
  std::unique_ptr<Daemon> d(new Daemon());
  if (absl::Status s = d->OpenStore(config); !s.ok()) return s;
  if (absl::Status s = d->RegisterDefaultInputs(config); !s.ok()) return s;
  if (absl::Status s = d->StartServices(config); !s.ok()) return s;
  if (absl::Status s = d->Listen(config); !s.ok()) return s;
  d->LogServing(config);
  return d;
}

absl::Status Daemon::OpenStore(const Config& config) {
  if (!config.token_file.empty()) {
    absl::StatusOr<std::string> token = ReadToken(config.token_file);
    if (!token.ok()) return token.status();
    auth_ = Authorizer(*std::move(token));
  }
  auth_.set_read_only(config.read_only);
  if (absl::Status path = CheckDbPath(config.db); !path.ok()) return path;
  if (config.read_only) {
    // Readers share the file (and it may sit on a read-only volume): no lock file, and no
    // disk-full reserve (a reader never writes).
    absl::StatusOr<std::unique_ptr<storage::Store>> store = storage::Store::OpenReadOnly(config.db);
    if (!store.ok()) return store.status();
    store_ = *std::move(store);
  } else {
    absl::StatusOr<std::unique_ptr<DbLock>> lock = DbLock::Acquire(config.db);
    if (!lock.ok()) return lock.status();
    lock_ = *std::move(lock);
    absl::StatusOr<std::unique_ptr<storage::Store>> store = storage::Store::Open(config.db);
    if (!store.ok()) return store.status();
    store_ = *std::move(store);
    if (!store_->reserve_held()) {
      spdlog::warn(
          "no room for the disk-full reserve next to {}: deleting maps may fail until "
          "space is freed",
          config.db);
    }
  }
  if (store_->recovered_builds() > 0) {
    spdlog::warn("{} build(s) left unfinished by a previous run were marked failed",
                 store_->recovered_builds());
  }
  return absl::OkStatus();
}

absl::Status Daemon::RegisterDefaultInputs(const Config& config) {
  if (config.read_only) return absl::OkStatus();
  const absl::Status defaults = RegisterDefaults(*store_, config.deploy_dir);
  if (defaults.ok()) return defaults;
  if (config.deploy_dir_given) {
    return absl::Status(defaults.code(),
                        fmt::format("--deploy-dir {}: {}", config.deploy_dir, defaults.message()));
  }
  // The default (bin/../share/foothold) may be missing from a binary copied elsewhere.
  spdlog::warn("default robot and surfaces not registered ({}); pass --deploy-dir",
               defaults.message());
  return absl::OkStatus();
}

absl::Status Daemon::StartServices(const Config& config) {
  MapManagerOptions options;
  options.build_threads = config.build_threads;
  options.max_queued_builds = config.max_queued_builds;
  options.cache_bytes = config.cache_mb << 20;
  options.page_reserve_bytes = config.page_reserve_mb << 20;
  options.map_max_bytes = config.map_max_mb << 20;
  options.map_max_build_seconds = 60.0 * config.map_max_minutes;
  maps_ = std::make_unique<MapManager>(*store_, options);
  if (absl::Status init = maps_->Init(); !init.ok()) return init;

  registry_service_ = std::make_unique<RegistryService>(*store_, *maps_, gate_, auth_);
  maps_service_ = std::make_unique<MapsService>(*maps_, gate_, auth_);
  artifacts_service_ = std::make_unique<ArtifactsService>(*store_, *maps_, gate_, auth_,
                                                          (config.map_max_mb + 64) << 20);
  plan_threads_ = config.plan_threads > 0
                      ? config.plan_threads
                      : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  plan_pool_ = std::make_unique<PlanPool>(plan_threads_, config.max_queued_plans);
  growth_ = std::make_unique<MapGrowth>(
      *maps_, GrowthOptions{.default_on = config.grow,
                            .max_vertices_added = config.grow_max_vertices,
                            .read_only = config.read_only,
                            .map_max_bytes = options.map_max_bytes});
  planner_service_ = std::make_unique<PlannerService>(*maps_, *growth_, gate_, *plan_pool_);

  if (!config.metrics_listen.empty()) {
    absl::StatusOr<std::unique_ptr<Metrics>> metrics =
        Metrics::Start(config.metrics_listen, *maps_);
    if (!metrics.ok()) return metrics.status();
    metrics_ = *std::move(metrics);
  }
  return absl::OkStatus();
}

absl::Status Daemon::Listen(const Config& config) {
  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int port = 0;
  absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> credentials = Credentials(config);
  if (!credentials.ok()) return credentials.status();
  // No SO_REUSEPORT: a second daemon on a port in use must fail, not share its traffic.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  builder.AddListeningPort(config.listen, *credentials, &port);
  // Message sizes (docs/hardening.md "Limits"): requests up to 16 MiB (surfaces are refused
  // above 8 MiB by their parser, batch items are small), answers up to 512 MiB (exports of
  // big maps). Status messages are bounded to 2 KiB (server/status.h).
  builder.SetMaxReceiveMessageSize(kMaxRequestBytes);
  builder.SetMaxSendMessageSize(kMaxResponseBytes);
  // One list: SetInterceptorCreators replaces whatever an earlier call set.
  std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> interceptors;
  interceptors.push_back(std::make_unique<UndecodableRequestFactory>());
  if (metrics_) interceptors.push_back(metrics_->PlanInterceptor());
  builder.experimental().SetInterceptorCreators(std::move(interceptors));
  builder.RegisterService(registry_service_.get());
  builder.RegisterService(maps_service_.get());
  builder.RegisterService(planner_service_.get());
  builder.RegisterService(artifacts_service_.get());
  if (config.max_connection_age_seconds > 0) {
    // Long-lived clients reconnect now and then, and their balancer then sees new replicas.
    builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_MS,
                               static_cast<int>(config.max_connection_age_seconds * 1000));
    // Calls in flight on an aged connection finish however long they take (a build's watch
    // stream can run for minutes); only new calls move to a new connection.
    builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_GRACE_MS,
                               std::numeric_limits<int>::max());
  }
  server_ = builder.BuildAndStart();
  if (!server_ || port == 0) {
    return absl::UnavailableError(fmt::format("cannot listen on {}", config.listen));
  }
  const std::string host = config.listen.substr(0, config.listen.rfind(':'));
  address_ = fmt::format("{}:{}", host, port);
  server_->GetHealthCheckService()->SetServingStatus(true);
  return absl::OkStatus();
}

void Daemon::LogServing(const Config& config) const {
  if (metrics_) spdlog::info("metrics on http://{}/metrics", metrics_->address());
  const std::string host = config.listen.substr(0, config.listen.rfind(':'));
  const bool loopback = host == "localhost" || host.rfind("127.", 0) == 0 || host == "[::1]";
  if (auth_.enabled() && config.tls_cert.empty() && !loopback) {
    spdlog::warn(
        "the token travels in plaintext to {}: serve TLS (--tls-cert, --tls-key) or listen "
        "on loopback",
        address_);
  }
  spdlog::info(
      "footholdd serving {} on {} (schema v{}, cache {} MiB, page reserve {} MiB, {} build "
      "thread(s), {} planning thread(s){}{}{})",
      config.db, address_, store_->schema_version(), config.cache_mb, config.page_reserve_mb,
      config.build_threads, plan_threads_,
      auth_.enabled() ? ", token required to change state" : "",
      config.tls_cert.empty() ? "" : ", TLS", config.read_only ? ", read-only" : "");
}

void Daemon::Shutdown(std::chrono::milliseconds grace) {
  if (stopped_) return;
  stopped_ = true;
  const auto t0 = std::chrono::steady_clock::now();
  server_->GetHealthCheckService()->SetServingStatus(false);
  gate_.Close();                                   // new RPCs: UNAVAILABLE
  maps_->CancelAll("footholdd is shutting down");  // build streams end with CANCELLED
  // Batch streams that go idle end themselves (RpcGate::kStreamLinger); at the end of the
  // grace period every stream is told to end with the daemon's own status.
  bool drained = false, swept = false;
  while (!drained && std::chrono::steady_clock::now() < t0 + grace) {
    drained = gate_.WaitIdle(
        std::min(t0 + grace, std::chrono::steady_clock::now() + RpcGate::kSweepInterval));
    if (!drained) {
      gate_.Sweep(/*force=*/false);
      swept = true;
    }
  }
  if (!drained) {
    gate_.Sweep(/*force=*/true);
    swept = true;
    drained = gate_.WaitIdle(std::chrono::steady_clock::now() + std::chrono::milliseconds(300));
  }
  if (!drained) {
    spdlog::warn("{} RPC(s) still running after the {} ms grace period; cancelling them",
                 gate_.in_flight(), grace.count());
  }
  // A stream a sweep ended has its status on the wire, and its client may still be writing.
  // Closed at once, a connection with a client's bytes unread is reset, and the reset drops
  // the status before the client reads it (the client saw "Broken pipe" in 1 of 15 busy
  // shutdowns): the connections stay open a moment first.
  if (swept) std::this_thread::sleep_for(kStatusLinger);
  // Nothing of ours is running now: close listeners and connections at once.
  server_->Shutdown(std::chrono::system_clock::now());
  maps_->Join();
  server_->Wait();
  spdlog::info(
      "drained in {:.0f} ms",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
}

Daemon::~Daemon() {
  if (server_) Shutdown(std::chrono::milliseconds(0));
}

}  // namespace foothold::server
