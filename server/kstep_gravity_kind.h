// The K-step map under gravity (core/kstep_gravity) as a server map kind, "kstep-gravity".
#ifndef FOOTHOLD_SERVER_KSTEP_GRAVITY_KIND_H_
#define FOOTHOLD_SERVER_KSTEP_GRAVITY_KIND_H_

#include <string_view>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/kstep_gravity/map.h"
#include "foothold/v1/maps.pb.h"
#include "foothold/v1/planner.pb.h"
#include "server/map_kinds.h"
#include "storage/map_spec.h"

namespace foothold::server::kstep_gravity_kind {

// Validates fully (kstep_gravity::Map::Check with max_bytes) naming the field.
absl::StatusOr<storage::KStepGravitySpec> SpecFromProto(const v1::KStepGravityParams& params,
                                                        const geometry::Surface& surface,
                                                        std::size_t max_bytes);
void SpecToProto(const storage::KStepGravitySpec& spec, v1::KStepGravityParams* out);
absl::StatusOr<BuiltMap> Build(const geometry::Surface& surface,
                               const storage::KStepGravitySpec& spec, const BuildControl& control);
absl::StatusOr<kstep_gravity::Map> Load(std::string_view blob, const geometry::Surface& surface);
absl::StatusOr<v1::PlanResponse> Plan(const kstep_gravity::Map& map,
                                      const v1::PlanRequest& request);
void Export(const kstep_gravity::Map& map, v1::KStepGravityExport* out);
void StatsToRecord(std::string_view stats_json, v1::MapRecord* out);

}  // namespace foothold::server::kstep_gravity_kind

#endif  // FOOTHOLD_SERVER_KSTEP_GRAVITY_KIND_H_
