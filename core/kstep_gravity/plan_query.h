// The query (thesis Alg. 4 and 5, made exact as in core/kstep/plan_query.h, over speed too).
//
// The start's flight meets the surface at p (generally not a discretised point), arriving
// with some velocity. Every way to leave p is considered and the lexicographic best
// (contacts, flight time) is taken: into the goal (without gravity: the first kind's
// shortest free direction of the cone; with gravity: aimed at the disc's centre at each
// allowed speed, both arcs); to any discretised point j at any allowed speed and arc, then
// the best map trajectory from j reachable from that arrival; or, if p is a discretised
// point, the best map trajectory from it. Candidates are ranked first and only then is each
// flight tested for freedom, best first. The plan then descends the map.
#ifndef FOOTHOLD_CORE_KSTEP_GRAVITY_PLAN_QUERY_H_
#define FOOTHOLD_CORE_KSTEP_GRAVITY_PLAN_QUERY_H_

#include "absl/status/statusor.h"
#include "core/kstep_gravity/map_data.h"

namespace foothold::kstep_gravity::internal {

absl::StatusOr<Plan> PlanFromMap(const MapData& map, const Vec2& start, const Vec2& velocity);

}  // namespace foothold::kstep_gravity::internal

#endif  // FOOTHOLD_CORE_KSTEP_GRAVITY_PLAN_QUERY_H_
