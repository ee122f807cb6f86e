// Recovery maps that grow where queries fail (thesis 6.1; pim::RecoveryMap::PlanGrowing), kept
// as versions of the stored map (storage::Store::PublishVersion).
//
// One growth at a time per map: a query that needs one waits for the map's growth lock (polling
// its termination), then plans again on the newest version (a growth just before it may already
// answer it) and grows that. So the same sequence of queries gives the same versions, byte for
// byte, and no query sees half a growth: plans in flight finish on the version they started on,
// later ones get the new version once it is stored. A map stops growing once its growths added
// GrowthOptions::max_vertices_added vertices. Thread-safe.
#ifndef FOOTHOLD_SERVER_MAP_GROWTH_H_
#define FOOTHOLD_SERVER_MAP_GROWTH_H_

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "absl/status/statusor.h"
#include "core/common/termination.h"
#include "server/map_manager.h"
#include "server/recovery_growth.h"

namespace foothold::server {

struct GrowthOptions {
  bool default_on = false;        // footholdd --grow
  int max_vertices_added = 5000;  // footholdd --grow-max-vertices
  bool read_only = false;         // footholdd --read-only: nothing grows
  std::size_t map_max_bytes = 0;  // a grown map's memory, as a build's (0: no limit)
};

class MapGrowth {
 public:
  MapGrowth(MapManager& maps, GrowthOptions options) : maps_(maps), options_(options) {}

  // How a plan on `map` may grow it; `stop` (the plan's) must outlive the hook.
  GrowHook HookFor(const LoadedMap& map, const Termination& stop);

 private:
  // The map a plan was made on: `planned`, the query's answer, is its.
  struct Seen {
    std::string name;
    int64_t id = 0;
    int64_t version = 0;
  };
  absl::StatusOr<GrownPlan> Grow(const Seen& seen, const pim::RecoveryQuery& query,
                                 pim::RecoveryAnswer planned, const Termination& stop);
  // The newest version, grown for `query` and stored, with the map's growth lock held.
  absl::StatusOr<GrownPlan> GrowLocked(const Seen& seen, const pim::RecoveryQuery& query,
                                       pim::RecoveryAnswer planned);
  // Stores the grown map of `plan` as the version after `base`.
  absl::StatusOr<std::shared_ptr<const LoadedMap>> Store(const LoadedMap& base,
                                                         const GrownPlan& plan);
  std::shared_ptr<std::timed_mutex> LockFor(const std::string& name);

  MapManager& maps_;
  const GrowthOptions options_;
  std::mutex mu_;
  std::unordered_map<std::string, std::shared_ptr<std::timed_mutex>> locks_;  // by map name
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_MAP_GROWTH_H_
