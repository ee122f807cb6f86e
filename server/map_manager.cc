#include "server/map_manager.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <boost/asio/post.hpp>
#include <chrono>
#include <new>

#include "core/geometry/surface_json.h"
#include "core/robot/urdf_import.h"
#include "server/fmt_absl.h"
#include "server/map_kinds.h"
#include "server/records.h"
#include "server/validate.h"
#include "text/quote.h"

namespace foothold::server {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// "kstep on 'thesis-room' {params}" for the one log line of a build.
std::string Describe(const BuildJob& job) {
  return fmt::format("{} on '{}' {}", storage::KindName(job.spec()), job.surface().name(),
                     storage::SpecToJson(job.spec()));
}

}  // namespace

MapManager::MapManager(storage::Store& store, MapManagerOptions options)
    : store_(store),
      options_(options),
      upkeep_(options.page_reserve_bytes),
      cache_(options.cache_bytes),
      pool_(static_cast<std::size_t>(std::max(1, options.build_threads))) {}

MapManager::~MapManager() {
  CancelAll("footholdd is shutting down");
  Join();
}

absl::Status MapManager::Init() {
  absl::StatusOr<std::vector<storage::MapRow>> rows = store_.ListMaps();
  if (!rows.ok()) return rows.status();
  std::lock_guard<std::mutex> lock(mu_);
  for (const storage::MapRow& row : *rows) {
    if (row.state == storage::MapState::kReady) ready_[row.name] = row.id;
  }
  return absl::OkStatus();
}

absl::StatusOr<std::shared_ptr<const geometry::Surface>> MapManager::SurfaceFor(
    std::string_view name) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = surfaces_.find(std::string(name));
    if (it != surfaces_.end()) return it->second;
  }
  absl::StatusOr<storage::SurfaceRow> row = store_.GetSurface(name);
  if (!row.ok()) return row.status();
  absl::StatusOr<geometry::Surface> surface = geometry::ParseSurfaceJson(row->json);
  if (!surface.ok()) {
    return absl::DataLossError(
        fmt::format("stored surface '{}' no longer parses: {}", name, surface.status().message()));
  }
  auto shared = std::make_shared<const geometry::Surface>(*std::move(surface));
  std::lock_guard<std::mutex> lock(mu_);
  surfaces_.emplace(std::string(name), shared);
  return shared;
}

absl::StatusOr<std::shared_ptr<const robot::RobotModel>> MapManager::RobotFor(
    std::string_view name) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = robots_.find(std::string(name));
    if (it != robots_.end()) return it->second;
  }
  absl::StatusOr<storage::RobotRow> row = store_.GetRobot(name);
  if (!row.ok()) return row.status();
  absl::StatusOr<robot::RobotModel> model = robot::ParseRobot(row->urdf, row->contacts_json);
  if (!model.ok()) {
    return absl::DataLossError(
        fmt::format("stored robot '{}' no longer parses: {}", name, model.status().message()));
  }
  auto shared = std::make_shared<const robot::RobotModel>(*std::move(model));
  std::lock_guard<std::mutex> lock(mu_);
  robots_.emplace(std::string(name), shared);
  return shared;
}

KindInputs MapManager::Inputs(std::shared_ptr<const geometry::Surface> surface) {
  return KindInputs{std::move(surface), [this](std::string_view robot) { return RobotFor(robot); }};
}

absl::StatusOr<MapManager::Started> MapManager::StartBuild(const v1::BuildMapRequest& request) {
  absl::Status ok = ValidateName("name", request.name());
  if (ok.ok()) ok = ValidateName("surface", request.surface());
  if (!ok.ok()) return ok;
  absl::StatusOr<std::shared_ptr<const geometry::Surface>> surface = SurfaceFor(request.surface());
  if (!surface.ok()) return surface.status();
  absl::StatusOr<storage::MapSpec> spec =
      SpecFromProto(request.spec(), Inputs(*surface),
                    MapLimits{options_.map_max_bytes, options_.map_max_build_seconds});
  if (!spec.ok()) return spec.status();

  std::lock_guard<std::mutex> lock(mu_);
  if (stopping_) return absl::UnavailableError("footholdd is shutting down; no new builds");
  const std::size_t capacity =
      static_cast<std::size_t>(std::max(1, options_.build_threads) + options_.max_queued_builds);
  if (jobs_.size() >= capacity) {
    // A full queue still answers for a map that exists.
    absl::StatusOr<storage::MapRow> live = store_.FindLiveMap(request.surface(), *spec);
    if (!live.ok()) {
      if (!absl::IsNotFound(live.status())) return live.status();
      return absl::ResourceExhaustedError(
          fmt::format("build queue is full ({} builds running or queued, at most {}); retry later",
                      jobs_.size(), capacity));
    }
  }
  absl::StatusOr<storage::BeginBuildResult> begin =
      store_.BeginBuild(request.name(), request.surface(), *spec);
  if (!begin.ok()) return begin.status();
  if (begin->existing) {
    if (begin->map.state == storage::MapState::kBuilding) {
      auto it = jobs_.find(begin->map.name);
      if (it != jobs_.end() && it->second->id() == begin->map.id) {
        return Started{it->second->snapshot().record, true, it->second};
      }
    }
    return Started{RecordFromRow(begin->map), true, nullptr};
  }
  auto job = std::make_shared<BuildJob>(RecordFromRow(begin->map), *surface, *spec);
  jobs_[job->name()] = job;
  // The info line comes when the build ends (one line per build).
  spdlog::debug("build queued: map '{}' (id {})", job->name(), job->id());
  boost::asio::post(pool_, [this, job] { Run(job); });
  return Started{job->snapshot().record, false, job};
}

void MapManager::Run(const std::shared_ptr<BuildJob>& job) {
  // However it ends, the build's working memory is freed and its map took pages of the
  // reserve: give the one back, fault the other in again.
  struct AfterBuild {
    MemoryUpkeep& upkeep;
    ~AfterBuild() { upkeep.Note(); }
  } after_build{upkeep_};
  const auto t0 = std::chrono::steady_clock::now();
  if (job->cancel_requested()) {
    FinishUnsuccessful(job, absl::CancelledError("cancelled before it started"), 0.0);
    return;
  }
  job->SetBuilding();
  BuildControl control;
  control.progress = [job](double f) { job->SetProgress(f); };
  control.stop.WithFlag(job->cancel_flag());
  control.max_bytes = options_.map_max_bytes;
  absl::StatusOr<BuiltMap> built = absl::InternalError("build did not run");
  try {
    built = BuildMap(Inputs(job->surface_ptr()), job->spec(), control);
  } catch (const std::bad_alloc&) {
    built = absl::ResourceExhaustedError("out of memory while building");
  } catch (const std::exception& e) {
    built = absl::InternalError(fmt::format("build threw: {}", e.what()));
  }
  const double seconds = SecondsSince(t0);
  if (!built.ok()) {
    FinishUnsuccessful(job, built.status(), seconds);
    return;
  }
  if (job->cancel_requested()) {
    FinishUnsuccessful(job, absl::CancelledError("cancelled"), seconds);
    return;
  }
  absl::Status published = store_.PublishMap(job->id(), built->blob, built->stats_json, seconds);
  if (!published.ok()) {
    FinishUnsuccessful(job,
                       absl::IsFailedPrecondition(published)
                           ? absl::CancelledError("the map was deleted during the build")
                           : published,
                       seconds);
    return;
  }
  const std::size_t bytes = MemoryBytes(built->map) + job->surface().loops().size() * 64;
  auto loaded = std::make_shared<const LoadedMap>(
      LoadedMap{job->id(), job->name(), job->surface_ptr(), std::move(built->map), bytes});
  const std::size_t blob_bytes = built->blob.size();
  absl::StatusOr<storage::MapRow> row = store_.GetMapById(job->id());
  v1::MapRecord record = row.ok() ? RecordFromRow(*row) : job->snapshot().record;
  bool deleted = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = jobs_.find(job->name());
    // Delete unregisters the job first: a map deleted right after it was published must not
    // come back through the index.
    deleted = it == jobs_.end() || it->second != job;
    if (!deleted) {
      jobs_.erase(it);
      ready_[job->name()] = job->id();
      cache_.Put(loaded);
    }
  }
  if (deleted) {
    FinishUnsuccessful(job, absl::CancelledError("the map was deleted during the build"), seconds);
    return;
  }
  if (build_observer_) build_observer_(storage::KindName(job->spec()), "ready", seconds);
  spdlog::info("build ready: map '{}' (id {}) {} in {:.3f} s, {} bytes stored, {} bytes in memory",
               job->name(), job->id(), Describe(*job), seconds, blob_bytes, loaded->bytes);
  job->Finish(std::move(record), absl::OkStatus());
}

void MapManager::FinishUnsuccessful(const std::shared_ptr<BuildJob>& job, absl::Status status,
                                    double seconds) {
  const bool cancelled = absl::IsCancelled(status) || job->cancel_requested();
  const std::string reason =
      BoundMessage(cancelled && !job->cancel_reason().empty() ? job->cancel_reason()
                                                              : std::string(status.message()));
  const storage::MapState state =
      cancelled ? storage::MapState::kCancelled : storage::MapState::kFailed;
  absl::Status ended = store_.EndBuild(job->id(), state, reason, seconds);
  if (!ended.ok()) {
    spdlog::error("map '{}' (id {}): could not record the end of its build: {}", job->name(),
                  job->id(), ended.message());
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = jobs_.find(job->name());
    if (it != jobs_.end() && it->second == job) jobs_.erase(it);
  }
  if (build_observer_) {
    build_observer_(storage::KindName(job->spec()), cancelled ? "cancelled" : "failed", seconds);
  }
  v1::MapRecord record = job->snapshot().record;
  record.set_state(cancelled ? v1::MAP_STATE_CANCELLED : v1::MAP_STATE_FAILED);
  record.set_error(reason);
  record.set_build_seconds(seconds);
  if (cancelled) {
    spdlog::info("build cancelled: map '{}' (id {}) {} after {:.3f} s: {}", job->name(), job->id(),
                 Describe(*job), seconds, reason);
    status =
        absl::CancelledError(fmt::format("build of map '{}' cancelled: {}", job->name(), reason));
  } else {
    spdlog::error("build failed: map '{}' (id {}) {} after {:.3f} s: {}", job->name(), job->id(),
                  Describe(*job), seconds, reason);
    status = absl::Status(status.code(),
                          fmt::format("build of map '{}' failed: {}", job->name(), reason));
  }
  job->Finish(std::move(record), std::move(status));
}

absl::StatusOr<MapManager::Started> MapManager::Watch(std::string_view name) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = jobs_.find(std::string(name));
    if (it != jobs_.end()) return Started{it->second->snapshot().record, true, it->second};
  }
  absl::StatusOr<storage::MapRow> row = store_.GetMap(name);
  if (!row.ok()) return row.status();
  return Started{RecordFromRow(*row), true, nullptr};
}

absl::StatusOr<v1::MapRecord> MapManager::Get(std::string_view name) {
  absl::StatusOr<Started> w = Watch(name);
  if (!w.ok()) return w.status();
  if (w->record.state() == v1::MAP_STATE_READY) {
    absl::StatusOr<std::vector<storage::MapVersionRow>> versions = Versions(w->record.id());
    if (!versions.ok()) return versions.status();
    VersionsToRecord(*versions, &w->record);
  }
  return w->record;
}

absl::StatusOr<storage::MapRow> MapManager::Row(int64_t id) { return store_.GetMapById(id); }

absl::StatusOr<std::vector<storage::MapVersionRow>> MapManager::Versions(int64_t id) {
  return store_.ListMapVersions(id);
}

absl::StatusOr<std::shared_ptr<const LoadedMap>> MapManager::PublishVersion(const LoadedMap& base,
                                                                            BuiltMap grown,
                                                                            std::string_view note,
                                                                            int vertices_added,
                                                                            int edges_added) {
  absl::StatusOr<storage::MapRow> row =
      store_.PublishVersion(base.id, storage::GrownVersion{.grown_from = base.version,
                                                           .blob = grown.blob,
                                                           .stats_json = grown.stats_json,
                                                           .note = note,
                                                           .vertices_added = vertices_added,
                                                           .edges_added = edges_added});
  if (!row.ok()) return row.status();
  const std::size_t bytes = MemoryBytes(grown.map) + base.surface->loops().size() * 64;
  auto loaded = std::make_shared<const LoadedMap>(
      LoadedMap{base.id, base.name, base.surface, std::move(grown.map), bytes, row->version});
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = ready_.find(base.name);
    if (it != ready_.end() && it->second == base.id) cache_.Put(loaded);
  }
  upkeep_.Note();  // what the cache evicted
  spdlog::info("map '{}' (id {}) grown to version {}: {} ({} bytes stored)", base.name, base.id,
               row->version, note, row->blob_bytes);
  return loaded;
}

absl::StatusOr<std::vector<v1::MapRecord>> MapManager::List() {
  absl::StatusOr<std::vector<storage::MapRow>> rows = store_.ListMaps();
  if (!rows.ok()) return rows.status();
  std::vector<v1::MapRecord> out;
  out.reserve(rows->size());
  std::lock_guard<std::mutex> lock(mu_);
  for (const storage::MapRow& row : *rows) {
    auto it = jobs_.find(row.name);
    if (it != jobs_.end() && it->second->id() == row.id) {
      out.push_back(it->second->snapshot().record);
    } else {
      out.push_back(RecordFromRow(row));
    }
  }
  return out;
}

absl::Status MapManager::Delete(std::string_view name) {
  std::shared_ptr<BuildJob> job;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = jobs_.find(std::string(name));
    if (it != jobs_.end()) {
      job = it->second;
      // Forgotten at once: the name is free while the build thread winds down.
      jobs_.erase(it);
    }
  }
  if (job) job->RequestCancel("the map was deleted");
  absl::Status deleted = store_.DeleteMap(name);
  if (!deleted.ok()) return deleted;
  std::lock_guard<std::mutex> lock(mu_);
  auto it = ready_.find(std::string(name));
  if (it != ready_.end()) {
    cache_.Erase(it->second);
    ready_.erase(it);
  }
  upkeep_.Note();
  spdlog::info("map '{}' deleted", name);
  return absl::OkStatus();
}

absl::StatusOr<v1::MapRecord> MapManager::Cancel(std::string_view name) {
  std::shared_ptr<BuildJob> job;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = jobs_.find(std::string(name));
    if (it != jobs_.end()) job = it->second;
  }
  if (!job) {
    absl::StatusOr<storage::MapRow> row = store_.GetMap(name);
    if (!row.ok()) return row.status();
    return absl::FailedPreconditionError(
        fmt::format("map '{}' is {}, not building; nothing to cancel", name,
                    storage::MapStateName(row->state)));
  }
  job->RequestCancel("cancelled by request");
  return job->snapshot().record;
}

absl::Status MapManager::NotReady(std::string_view name) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = jobs_.find(std::string(name));
    if (it != jobs_.end()) {
      const v1::MapRecord r = it->second->snapshot().record;
      return absl::FailedPreconditionError(
          r.state() == v1::MAP_STATE_QUEUED
              ? fmt::format("map '{}' is queued for building, not ready yet", name)
              : fmt::format("map '{}' is still building ({:.0f}% done)", name,
                            100.0 * r.progress()));
    }
  }
  absl::StatusOr<storage::MapRow> row = store_.GetMap(name);
  if (!row.ok()) return row.status();
  return absl::FailedPreconditionError(fmt::format("map '{}' is {} ({}); rebuild it", name,
                                                   storage::MapStateName(row->state), row->error));
}

absl::StatusOr<std::shared_ptr<const LoadedMap>> MapManager::Acquire(std::string_view name) {
  int64_t id = 0;
  std::string key(name);
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = ready_.find(key);
    if (it != ready_.end()) id = it->second;
  }
  if (id == 0) return NotReady(name);
  if (std::shared_ptr<const LoadedMap> hit = cache_.Get(id)) return hit;

  std::promise<LoadResult> promise;
  std::shared_future<LoadResult> future;
  bool leader = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = loading_.find(id);
    if (it != loading_.end()) {
      future = it->second;
    } else {
      future = promise.get_future().share();
      loading_.emplace(id, future);
      leader = true;
    }
  }
  if (leader) {
    LoadResult result = LoadFromStore(id, key);
    {
      std::lock_guard<std::mutex> lock(mu_);
      loading_.erase(id);
      auto it = ready_.find(key);
      // Cache it only if it was not deleted meanwhile.
      if (result.ok() && it != ready_.end() && it->second == id) cache_.Put(*result);
    }
    upkeep_.Note();  // the blob read and anything the cache evicted
    promise.set_value(std::move(result));
  }
  return future.get();
}

MapManager::LoadResult MapManager::LoadFromStore(int64_t id, const std::string& name) {
  // Whatever a stored blob does, the waiters on this load get an answer (an exception here
  // left them waiting for ever).
  try {
    return LoadFromStoreUnguarded(id, name);
  } catch (const std::exception& e) {
    spdlog::error("map '{}' (id {}) failed to load: {}", name, id, BoundMessage(e.what()));
    return absl::DataLossError(
        fmt::format("stored map '{}' does not load: {}", name, BoundMessage(e.what())));
  }
}

MapManager::LoadResult MapManager::LoadFromStoreUnguarded(int64_t id, const std::string& name) {
  const auto t0 = std::chrono::steady_clock::now();
  absl::StatusOr<storage::MapRow> row = store_.GetMapById(id);
  if (!row.ok()) return row.status();
  absl::StatusOr<std::shared_ptr<const geometry::Surface>> surface = SurfaceFor(row->surface_name);
  if (!surface.ok()) return surface.status();
  int64_t version = 1;
  absl::StatusOr<std::string> blob = store_.ReadMapBlob(id, &version);
  if (!blob.ok()) return blob.status();
  absl::StatusOr<AnyMap> map = LoadMap(row->spec, *blob, Inputs(*surface));
  if (!map.ok()) {
    spdlog::error("map '{}' (id {}) failed to load: {}", name, id,
                  BoundMessage(map.status().message()));
    return absl::DataLossError(
        fmt::format("stored map '{}' does not load: {}", name, map.status().message()));
  }
  const std::size_t bytes = MemoryBytes(*map) + (*surface)->loops().size() * 64;
  auto loaded = std::make_shared<const LoadedMap>(
      LoadedMap{id, name, *surface, *std::move(map), bytes, version});
  spdlog::info("map '{}' (id {}) loaded from the store in {:.1f} ms ({} bytes stored)", name, id,
               1e3 * SecondsSince(t0), blob->size());
  return loaded;
}

std::size_t MapManager::builds_in_flight() {
  std::lock_guard<std::mutex> lock(mu_);
  return jobs_.size();
}

void MapManager::AddReady(const std::string& name, int64_t id) {
  std::lock_guard<std::mutex> lock(mu_);
  ready_[name] = id;
}

void MapManager::CancelAll(const std::string& reason) {
  std::lock_guard<std::mutex> lock(mu_);
  stopping_ = true;
  for (auto& [name, job] : jobs_) job->RequestCancel(reason);
}

void MapManager::Join() { pool_.join(); }

}  // namespace foothold::server
