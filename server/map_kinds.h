// Everything the server does that depends on the map kind, behind one dispatch point:
// parameters from the wire, building, loading, planning, exporting and statistics.
#ifndef FOOTHOLD_SERVER_MAP_KINDS_H_
#define FOOTHOLD_SERVER_MAP_KINDS_H_

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/common/termination.h"
#include "core/geometry/surface.h"
#include "core/robot/model.h"
#include "foothold/v1/maps.pb.h"
#include "foothold/v1/planner.pb.h"
#include "server/any_map.h"
#include "server/recovery_growth.h"
#include "storage/map_spec.h"

namespace foothold::server {

// The registered inputs of a map: its surface, and robots by name (NotFound naming it).
using RobotLookup =
    std::function<absl::StatusOr<std::shared_ptr<const robot::RobotModel>>(std::string_view)>;
struct KindInputs {
  std::shared_ptr<const geometry::Surface> surface;
  RobotLookup robot;
};

// What the service builds at most (0: no limit): refused before any record is made.
struct MapLimits {
  std::size_t max_bytes = 0;       // a map's memory
  double max_build_seconds = 0.0;  // a recovery build's estimated time (pim::RecoveryMap::Check)
};

// Validates the wire parameters against the inputs they will be built from.
absl::StatusOr<storage::MapSpec> SpecFromProto(const v1::MapSpec& spec, const KindInputs& inputs,
                                               const MapLimits& limits);
void SpecToProto(const storage::MapSpec& spec, v1::MapSpec* out);

struct BuildControl {
  std::function<void(double)> progress;
  Termination stop;  // the build's: `maps cancel`, deletion, shutdown
  std::size_t max_bytes = 0;
};

struct BuiltMap {
  AnyMap map;
  std::string blob;        // what storage keeps
  std::string stats_json;  // kind-specific statistics, stored with the map
};

absl::StatusOr<BuiltMap> BuildMap(const KindInputs& inputs, const storage::MapSpec& spec,
                                  const BuildControl& control);
absl::StatusOr<AnyMap> LoadMap(const storage::MapSpec& spec, std::string_view blob,
                               const KindInputs& inputs);
std::size_t MemoryBytes(const AnyMap& map);

// Bad queries are InvalidArgument naming the field; an infeasible plan is a value. `stop`: the
// caller's deadline and cancellation (a plan not started once it says stop is its status;
// kinds that can run long poll it). `stop` must outlive the call. `grow`: how a recovery map
// may grow for the query (recovery_growth.h); other kinds never grow.
absl::StatusOr<v1::PlanResponse> Plan(const AnyMap& map, const v1::PlanRequest& request,
                                      const Termination& stop = Termination::Never(),
                                      const GrowHook& grow = {});
void Export(const AnyMap& map, v1::ExportMapResponse* out);
// Fills the record's stats oneof from the stored statistics.
void StatsToRecord(const storage::MapSpec& spec, std::string_view stats_json, v1::MapRecord* out);

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_MAP_KINDS_H_
