// Everything the server does that depends on the map kind, behind one dispatch point:
// parameters from the wire, building, loading, planning, exporting and statistics.
#ifndef FOOTHOLD_SERVER_MAP_KINDS_H_
#define FOOTHOLD_SERVER_MAP_KINDS_H_

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "foothold/v1/maps.pb.h"
#include "foothold/v1/planner.pb.h"
#include "server/any_map.h"
#include "storage/map_spec.h"

namespace foothold::server {

// Validates the wire parameters against the surface they will be built on.
absl::StatusOr<storage::MapSpec> SpecFromProto(const v1::MapSpec& spec,
                                               const geometry::Surface& surface,
                                               std::size_t max_bytes);
void SpecToProto(const storage::MapSpec& spec, v1::MapSpec* out);

struct BuildControl {
  std::function<void(double)> progress;
  const std::atomic<bool>* cancel = nullptr;
  std::size_t max_bytes = 0;
};

struct BuiltMap {
  AnyMap map;
  std::string blob;        // what storage keeps
  std::string stats_json;  // kind-specific statistics, stored with the map
};

absl::StatusOr<BuiltMap> BuildMap(const geometry::Surface& surface, const storage::MapSpec& spec,
                                  const BuildControl& control);
absl::StatusOr<AnyMap> LoadMap(const storage::MapSpec& spec, std::string_view blob,
                               const geometry::Surface& surface);
std::size_t MemoryBytes(const AnyMap& map);

// Bad queries are InvalidArgument naming the field; an infeasible plan is a value.
absl::StatusOr<v1::PlanResponse> Plan(const AnyMap& map, const v1::PlanRequest& request);
void Export(const AnyMap& map, v1::ExportMapResponse* out);
// Fills the record's stats oneof from the stored statistics.
void StatsToRecord(const storage::MapSpec& spec, std::string_view stats_json, v1::MapRecord* out);

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_MAP_KINDS_H_
