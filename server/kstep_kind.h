// The K-step reachability map as a server map kind.
#ifndef FOOTHOLD_SERVER_KSTEP_KIND_H_
#define FOOTHOLD_SERVER_KSTEP_KIND_H_

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/kstep/map.h"
#include "foothold/v1/maps.pb.h"
#include "foothold/v1/planner.pb.h"
#include "server/map_kinds.h"
#include "storage/map_spec.h"

namespace foothold::server::kstep_kind {

// Validates fully (kstep::Map::Check, with max_bytes), so a build that is accepted only fails
// for reasons that appear while building.
absl::StatusOr<storage::KStepSpec> SpecFromProto(const v1::KStepParams& params,
                                                 const geometry::Surface& surface,
                                                 std::size_t max_bytes);
void SpecToProto(const storage::KStepSpec& spec, v1::KStepParams* out);
absl::StatusOr<BuiltMap> Build(const geometry::Surface& surface, const storage::KStepSpec& spec,
                               const BuildControl& control);
absl::StatusOr<kstep::Map> Load(std::string_view blob, const geometry::Surface& surface);
absl::StatusOr<v1::PlanResponse> Plan(const kstep::Map& map, const v1::PlanRequest& request);
void Export(const kstep::Map& map, v1::KStepExport* out);
void StatsToRecord(std::string_view stats_json, v1::MapRecord* out);

}  // namespace foothold::server::kstep_kind

#endif  // FOOTHOLD_SERVER_KSTEP_KIND_H_
