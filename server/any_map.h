// A built map of any kind, as the server holds it in memory. A new map kind adds an
// alternative here and its cases in map_kinds.cc.
#ifndef FOOTHOLD_SERVER_ANY_MAP_H_
#define FOOTHOLD_SERVER_ANY_MAP_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>

#include "core/geometry/surface.h"
#include "core/kstep/map.h"
#include "core/kstep_gravity/map.h"
#include "core/pim/recovery_map.h"
#include "core/robot/model.h"
#include "storage/map_spec.h"

namespace foothold::server {

// A recovery map holds its own copies of the robot and the ground it was built for.
using RecoveryMap = pim::RecoveryMap;

using AnyMap = std::variant<kstep::Map, RecoveryMap, kstep_gravity::Map>;

// A ready map loaded into the cache; immutable and shared by every plan that uses it.
struct LoadedMap {
  int64_t id = 0;
  std::string name;
  std::shared_ptr<const geometry::Surface> surface;
  AnyMap map;
  std::size_t bytes = 0;  // what the cache charges for it
  int64_t version = 1;    // of the stored map (storage::MapRow::version)
  // (No default member for `map`: a map kind need not be default-constructible.)
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_ANY_MAP_H_
