// The query (thesis Alg. 4 and 5, made exact): from a start state to a plan.
//
// The start ray's first contact p is generally not a discretised point. Every way to leave
// p within its cone is considered and the lexicographic best (contacts, length) is taken:
//  * straight into the goal disc (the length-optimal direction of the cone that sees the disc;
//    if an obstacle blocks it, a fan of directions across that interval);
//  * to any discretised point j whose segment from p is free and in the cone, then the best
//    map trajectory from j reachable from p -> j (or straight into the goal if p -> j meets
//    the disc);
//  * if p is a discretised point itself, the best map trajectory from it.
// Candidates are ranked by their cost first; only then is each segment tested, best first,
// so a query tests few segments. The plan then descends the map: from each trajectory to
// its best successor (k - 1, least cost-to-go).
#ifndef FOOTHOLD_CORE_KSTEP_PLAN_QUERY_H_
#define FOOTHOLD_CORE_KSTEP_PLAN_QUERY_H_

#include "absl/status/statusor.h"
#include "core/kstep/map.h"
#include "core/kstep/map_data.h"

namespace foothold::kstep::internal {

absl::StatusOr<Plan> PlanFromMap(const MapData& map, const Vec2& start, const Vec2& direction);

}  // namespace foothold::kstep::internal

#endif  // FOOTHOLD_CORE_KSTEP_PLAN_QUERY_H_
