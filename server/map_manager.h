// The server's maps: which are ready (an in-memory index over the store), the LRU cache of
// loaded maps, and the builds in flight on a Boost.Asio thread pool with a bounded queue.
// footholdd is the only writer of its database, so the index stays in step with the store.
#ifndef FOOTHOLD_SERVER_MAP_MANAGER_H_
#define FOOTHOLD_SERVER_MAP_MANAGER_H_

#include <atomic>
#include <boost/asio/thread_pool.hpp>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/robot/model.h"
#include "foothold/v1/maps.pb.h"
#include "server/any_map.h"
#include "server/build_job.h"
#include "server/map_cache.h"
#include "server/map_kinds.h"
#include "server/memory_upkeep.h"
#include "storage/store.h"

namespace foothold::server {

struct MapManagerOptions {
  int build_threads = 1;
  // Builds waiting for a thread beyond the running ones; more is RESOURCE_EXHAUSTED.
  int max_queued_builds = 4;
  std::size_t cache_bytes = std::size_t{512} << 20;
  std::size_t map_max_bytes = std::size_t{2} << 30;
  double map_max_build_seconds = 3600.0;  // a recovery build's estimated time
  // Huge pages kept faulted in for K-step builds (MemoryUpkeep; 0: none).
  std::size_t page_reserve_bytes = 0;
};

class MapManager {
 public:
  MapManager(storage::Store& store, MapManagerOptions options);
  ~MapManager();

  // Reads the ready maps from the store.
  absl::Status Init();

  struct Started {
    v1::MapRecord record;
    bool existing = false;
    std::shared_ptr<BuildJob> job;  // set while the build is in flight
  };
  absl::StatusOr<Started> StartBuild(const v1::BuildMapRequest& request);
  absl::StatusOr<Started> Watch(std::string_view name);
  absl::StatusOr<v1::MapRecord> Get(std::string_view name);
  absl::StatusOr<std::vector<v1::MapRecord>> List();
  absl::Status Delete(std::string_view name);
  absl::StatusOr<v1::MapRecord> Cancel(std::string_view name);

  // A ready map, from the cache or loaded from the store (once, however many ask at once).
  // FailedPrecondition while it builds or if it failed; NotFound if there is no such map.
  absl::StatusOr<std::shared_ptr<const LoadedMap>> Acquire(std::string_view name);

  // Registered surfaces, parsed once (they are immutable once registered).
  absl::StatusOr<std::shared_ptr<const geometry::Surface>> SurfaceFor(std::string_view name);

  // Registered robots, parsed once (immutable once registered).
  absl::StatusOr<std::shared_ptr<const robot::RobotModel>> RobotFor(std::string_view name);

  // A stored map's row by id (its spec and version), and its version history, oldest first.
  absl::StatusOr<storage::MapRow> Row(int64_t id);
  absl::StatusOr<std::vector<storage::MapVersionRow>> Versions(int64_t id);
  // Stores `grown` (a map grown from `base`, which must be the newest version) as the next
  // version and serves it from now on; plans holding `base` finish on it. FailedPrecondition
  // when `base` is no longer the newest (deleted, rebuilt or grown meanwhile).
  absl::StatusOr<std::shared_ptr<const LoadedMap>> PublishVersion(const LoadedMap& base,
                                                                  BuiltMap grown,
                                                                  std::string_view note,
                                                                  int vertices_added,
                                                                  int edges_added);

  // Indexes a map published ready behind the manager's back (an imported artifact).
  void AddReady(const std::string& name, int64_t id);

  // Shutdown: refuse new builds and cancel running ones; Join waits for the pool.
  void CancelAll(const std::string& reason);
  void Join();

  const MapCache& cache() const { return cache_; }
  // Growths of recovery maps (map_growth.h), by how they ended (metrics).
  enum class GrowthOutcome { kStored, kNotKept, kNotStored, kCount };
  void CountGrowth(GrowthOutcome outcome) {
    growths_[static_cast<int>(outcome)].fetch_add(1, std::memory_order_relaxed);
  }
  std::uint64_t growths(GrowthOutcome outcome) const {
    return growths_[static_cast<int>(outcome)].load(std::memory_order_relaxed);
  }
  // Builds accepted and not yet finished (running or waiting for a thread).
  std::size_t builds_in_flight();
  // Called once at the end of every build, from its thread: kind, "ready", "failed" or
  // "cancelled", and its seconds. Set before the first build (metrics).
  using BuildObserver = std::function<void(std::string_view, std::string_view, double)>;
  void set_build_observer(BuildObserver observer) { build_observer_ = std::move(observer); }

 private:
  using LoadResult = absl::StatusOr<std::shared_ptr<const LoadedMap>>;
  void Run(const std::shared_ptr<BuildJob>& job);
  void FinishUnsuccessful(const std::shared_ptr<BuildJob>& job, absl::Status status,
                          double seconds);
  LoadResult LoadFromStore(int64_t id, const std::string& name);
  LoadResult LoadFromStoreUnguarded(int64_t id, const std::string& name);
  absl::Status NotReady(std::string_view name);
  KindInputs Inputs(std::shared_ptr<const geometry::Surface> surface);

  storage::Store& store_;
  const MapManagerOptions options_;
  MemoryUpkeep upkeep_;  // before the cache: the maps it frees are freed while it lives
  MapCache cache_;
  boost::asio::thread_pool pool_;

  std::mutex mu_;
  bool stopping_ = false;
  std::unordered_map<std::string, int64_t> ready_;  // name -> id
  std::unordered_map<std::string, std::shared_ptr<BuildJob>> jobs_;
  std::unordered_map<int64_t, std::shared_future<LoadResult>> loading_;
  std::unordered_map<std::string, std::shared_ptr<const geometry::Surface>> surfaces_;
  std::unordered_map<std::string, std::shared_ptr<const robot::RobotModel>> robots_;
  BuildObserver build_observer_;
  std::atomic<std::uint64_t> growths_[static_cast<int>(GrowthOutcome::kCount)] = {};
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_MAP_MANAGER_H_
