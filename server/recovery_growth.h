// What a recovery plan needs to grow its map (RecoveryQuery.grow; thesis 6.1, incremental
// maps): recovery_kind::Plan asks the hook, the daemon's MapGrowth (map_growth.h) grows the
// newest stored version of the map and stores what grew.
#ifndef FOOTHOLD_SERVER_RECOVERY_GROWTH_H_
#define FOOTHOLD_SERVER_RECOVERY_GROWTH_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "core/pim/recovery_map.h"
#include "core/pim/recovery_query.h"

namespace foothold::server {

// A plan made by growing the map.
struct GrownPlan {
  pim::RecoveryAnswer answer;
  pim::RecoveryGrowth growth;
  // The map `answer` was made on, when it is not the one the query was first planned on: the
  // grown map, or a newer version (or a rebuild) stored while the query waited to grow.
  std::optional<pim::RecoveryMap> map;
  int64_t version = 0;  // the stored version `answer` was made on
  bool stored = false;  // the grown map is that version
  std::string reason;   // why it did not grow or was not stored
};

struct GrowHook {
  int64_t version = 1;      // of the map being planned on
  bool default_on = false;  // grow when the query does not say
  // Set: this daemon does not grow maps, and why (it serves a read-only database).
  std::string refused;
  // Grows the newest version of the map for the query, whose start could not be steered onto
  // it, and stores what grew. `planned` is the query's answer on version `version` (used as it
  // is while that is still the newest; a newer one is planned again). Empty: maps cannot grow
  // here.
  std::function<absl::StatusOr<GrownPlan>(const pim::RecoveryQuery&, pim::RecoveryAnswer planned)>
      grow;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_RECOVERY_GROWTH_H_
