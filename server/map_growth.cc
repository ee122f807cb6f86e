#include "server/map_growth.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <variant>

#include "core/pim/contact_state.h"
#include "server/fmt_absl.h"
#include "server/recovery_kind.h"

namespace foothold::server {
namespace {

// How often a query waiting for a map's growth lock polls its own termination.
constexpr std::chrono::milliseconds kLockPoll{10};

int64_t VerticesAdded(const std::vector<storage::MapVersionRow>& versions) {
  int64_t added = 0;
  for (const storage::MapVersionRow& v : versions) added += v.vertices_added;
  return added;
}

// "grown in toe+knee+hip+hand: +9 vertices, +48 edges" for the version's history line.
std::string Note(const pim::RecoveryMap& map, const pim::RecoveryGrowth& growth) {
  return fmt::format("grown in {} for a start that the map did not answer: +{} vertices, +{} edges",
                     pim::StateName(growth.state, map.model().contact_names()),
                     growth.vertices_added, growth.edges_added);
}

}  // namespace

GrowHook MapGrowth::HookFor(const LoadedMap& map, const Termination& stop) {
  GrowHook hook;
  hook.version = map.version;
  hook.default_on = options_.default_on;
  if (options_.read_only) {
    hook.refused = "this footholdd serves a read-only database: its maps do not grow";
    return hook;
  }
  hook.grow = [this, seen = Seen{map.name, map.id, map.version}, &stop](
                  const pim::RecoveryQuery& query, pim::RecoveryAnswer planned) {
    return Grow(seen, query, std::move(planned), stop);
  };
  return hook;
}

std::shared_ptr<std::timed_mutex> MapGrowth::LockFor(const std::string& name) {
  std::lock_guard<std::mutex> lock(mu_);
  std::shared_ptr<std::timed_mutex>& m = locks_[name];
  if (!m) m = std::make_shared<std::timed_mutex>();
  return m;
}

absl::StatusOr<GrownPlan> MapGrowth::Grow(const Seen& seen, const pim::RecoveryQuery& query,
                                          pim::RecoveryAnswer planned, const Termination& stop) {
  const std::string& name = seen.name;
  const std::shared_ptr<std::timed_mutex> growing = LockFor(name);
  std::unique_lock<std::timed_mutex> lock(*growing, std::defer_lock);
  while (!lock.try_lock_for(kLockPoll)) {
    if (stop.ShouldStop()) return stop.Status("waiting to grow map '" + name + "'");
  }
  return GrowLocked(seen, query, std::move(planned));
}

absl::StatusOr<std::shared_ptr<const LoadedMap>> MapGrowth::Store(const LoadedMap& base,
                                                                  const GrownPlan& plan) {
  absl::StatusOr<storage::MapRow> row = maps_.Row(base.id);
  if (!row.ok()) return row.status();
  const auto* spec = std::get_if<storage::RecoverySpec>(&row->spec);
  if (spec == nullptr) return absl::FailedPreconditionError("it is no longer a recovery map");
  absl::StatusOr<BuiltMap> built = recovery_kind::Grown(*plan.map, *spec, options_.map_max_bytes);
  if (!built.ok()) return built.status();
  return maps_.PublishVersion(base, *std::move(built), Note(*plan.map, plan.growth),
                              plan.growth.vertices_added, plan.growth.edges_added);
}

absl::StatusOr<GrownPlan> MapGrowth::GrowLocked(const Seen& seen, const pim::RecoveryQuery& query,
                                                pim::RecoveryAnswer planned) {
  const std::string& name = seen.name;
  absl::StatusOr<std::shared_ptr<const LoadedMap>> newest = maps_.Acquire(name);
  if (!newest.ok()) return newest.status();
  const LoadedMap& base = **newest;
  const auto* map = std::get_if<RecoveryMap>(&base.map);
  if (map == nullptr) return absl::FailedPreconditionError("map '" + name + "' was rebuilt");
  GrownPlan out;
  out.version = base.version;
  // A growth stored (or a rebuild) while this query waited may answer it: plan again. The
  // answer is then written out with that map (a rebuild may have another robot).
  if (base.id != seen.id || base.version != seen.version) {
    absl::StatusOr<pim::RecoveryAnswer> again = map->Plan(query);
    if (!again.ok()) return again.status();
    planned = *std::move(again);
    out.map = *map;
  }
  absl::StatusOr<std::vector<storage::MapVersionRow>> versions = maps_.Versions(base.id);
  if (!versions.ok()) return versions.status();
  const int64_t added = VerticesAdded(*versions);
  if (added >= options_.max_vertices_added) {
    out.answer = std::move(planned);
    out.reason = fmt::format(
        "map '{}' does not grow any more: its growths added {} vertices, the most "
        "footholdd --grow-max-vertices allows ({})",
        name, added, options_.max_vertices_added);
    return out;
  }
  if (pim::GrowthCouldHelp(planned.plan)) {
    spdlog::info("map '{}' version {}: growing for a start it does not answer ({})", name,
                 base.version, planned.plan.reason);
  }
  absl::StatusOr<pim::RecoveryMap::GrownAnswer> grown = map->GrowAfter(query, std::move(planned));
  if (!grown.ok()) return grown.status();
  out.answer = std::move(grown->answer);
  out.growth = grown->growth;
  if (!grown->growth.grew) {
    if (out.growth.tried) maps_.CountGrowth(MapManager::GrowthOutcome::kNotKept);
    return out;  // growth.reason says why
  }
  out.map = *grown->map;

  // The plan stands on the grown map whatever happens next; storing it is for later queries.
  absl::StatusOr<std::shared_ptr<const LoadedMap>> published = Store(base, out);
  if (!published.ok()) {
    maps_.CountGrowth(MapManager::GrowthOutcome::kNotStored);
    spdlog::warn("map '{}': a growth was not stored: {}", name, published.status().message());
    out.reason = fmt::format("the grown map was not stored ({}); the plan was made on it",
                             published.status().message());
    return out;
  }
  maps_.CountGrowth(MapManager::GrowthOutcome::kStored);
  out.stored = true;
  out.version = (*published)->version;
  spdlog::info("map '{}': grown to version {} (+{} vertices)", name, out.version,
               out.growth.vertices_added);
  return out;
}

}  // namespace foothold::server
