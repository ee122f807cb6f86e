// What the two K-step map kinds (kstep_kind.cc, kstep_gravity_kind.cc) do the same way: build
// (the options from the service's control, the blob, the statistics: both maps count the same
// things), check a query's kind and vectors, and export the goal and the points.
#ifndef FOOTHOLD_SERVER_KSTEP_SHARED_H_
#define FOOTHOLD_SERVER_KSTEP_SHARED_H_

#include <google/protobuf/repeated_ptr_field.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/kstep/map.h"
#include "foothold/v1/maps.pb.h"
#include "foothold/v1/planner.pb.h"
#include "server/map_kinds.h"

namespace foothold::server {

// `KStepMap` is kstep::Map or kstep_gravity::Map, `Options` its BuildOptions.
template <typename KStepMap, typename Options, typename Params>
absl::StatusOr<BuiltMap> BuildKStepMap(const geometry::Surface& surface, const Params& params,
                                       const BuildControl& control) {
  Options options;
  options.progress = control.progress;
  options.stop = control.stop;
  if (control.max_bytes > 0) options.max_bytes = control.max_bytes;
  absl::StatusOr<KStepMap> map = KStepMap::Build(surface, params, options);
  if (!map.ok()) return map.status();
  nlohmann::json stats = {{"num_points", map->points().size()},
                          {"num_trajectories", map->trajectories().size()},
                          {"num_unreachable", map->num_unreachable()},
                          {"k_max", map->k_max()}};
  std::string blob = map->Serialize();
  return BuiltMap{AnyMap(std::in_place_type<KStepMap>, *std::move(map)), std::move(blob),
                  stats.dump()};
}

// INVALID_ARGUMENT unless `request` holds the query `expected` ("kstep"), naming the map's
// kind (`map_kind`: "a kstep map").
absl::Status CheckQueryKind(const v1::PlanRequest& request, v1::PlanRequest::QueryCase expected,
                            std::string_view query, std::string_view map_kind);
// INVALID_ARGUMENT naming `field` unless the vector is there and finite.
absl::Status CheckVec2(std::string_view field, bool present, const v1::Vec2& v);

// The statistics BuildKStepMap stored; nullopt for text that is not a JSON object.
std::optional<v1::KStepStats> KStepStatsFromJson(std::string_view stats_json);

void ExportGoal(const kstep::Goal& goal, v1::Disc* out);
void ExportPoints(const std::vector<geometry::SurfacePoint>& points,
                  google::protobuf::RepeatedPtrField<v1::KStepPoint>* out);

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_KSTEP_SHARED_H_
