// The recovery map (core/pim/recovery_map.h) as a server map kind: parameters,
// build, load, statistics (this file) and the plan RPC (recovery_plan.cc).
#ifndef FOOTHOLD_SERVER_RECOVERY_KIND_H_
#define FOOTHOLD_SERVER_RECOVERY_KIND_H_

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "foothold/v1/maps.pb.h"
#include "foothold/v1/planner.pb.h"
#include "server/map_kinds.h"
#include "server/recovery_growth.h"
#include "storage/map_spec.h"

namespace foothold::server::recovery_kind {

inline constexpr double kDefaultStep = 0.3;
inline constexpr double kMinStep = 0.05, kMaxStep = 2.0;

// Unknown robot: NotFound naming it. The surface must be one open profile, the step in
// [kMinStep, kMaxStep], build limits named by joint and in range (the rest: the robot's), and
// the map's estimated size and build time within `limits` (pim::RecoveryMap::Check), else
// RESOURCE_EXHAUSTED with the estimate.
absl::StatusOr<storage::RecoverySpec> SpecFromProto(const v1::RecoveryParams& params,
                                                    const KindInputs& inputs,
                                                    const MapLimits& limits);
void SpecToProto(const storage::RecoverySpec& spec, v1::RecoveryParams* out);
absl::StatusOr<BuiltMap> Build(const KindInputs& inputs, const storage::RecoverySpec& spec,
                               const BuildControl& control);
// Sharded builds (foothold-build --shard, pim::RecoveryMap::BuildShard): one shard's opaque
// part, and the map from every part (`parts` null: a one-process build, as Build).
absl::StatusOr<std::string> BuildShard(const KindInputs& inputs, const storage::RecoverySpec& spec,
                                       const BuildControl& control, int shard, int num_shards);
absl::StatusOr<BuiltMap> BuildOrMerge(const KindInputs& inputs, const storage::RecoverySpec& spec,
                                      const BuildControl& control,
                                      const std::vector<std::string>* parts);
absl::StatusOr<RecoveryMap> Load(std::string_view blob, const storage::RecoverySpec& spec,
                                 const KindInputs& inputs);
void StatsToRecord(std::string_view stats_json, v1::MapRecord* out);
void Export(const RecoveryMap& map, v1::RecoveryExport* out);

// recovery_plan.cc
// `stop` is polled by the query and its replay. A start that rests but does not plan (it cannot
// be steered onto the map, or what it reaches leads to no standing pose: GrowthCouldHelp) grows
// the map through `grow` when the query (or grow.default_on) allows it.
absl::StatusOr<v1::PlanResponse> Plan(const RecoveryMap& map, const v1::PlanRequest& request,
                                      const Termination& stop, const GrowHook& grow = {});

// A grown map as the next version to store (the statistics Build stores, the blob); over
// `max_bytes` in memory (0: no limit) it is ResourceExhausted.
absl::StatusOr<BuiltMap> Grown(const RecoveryMap& map, const storage::RecoverySpec& spec,
                               std::size_t max_bytes);

}  // namespace foothold::server::recovery_kind

#endif  // FOOTHOLD_SERVER_RECOVERY_KIND_H_
