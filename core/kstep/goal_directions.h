// Directions from a contact straight into the goal disc, within the contact's cone.
//
// The directions of the cone that see the disc form an interval; the shortest path is the one
// closest to the disc's centre. Obstacles can hide parts of the interval. As the direction
// turns, the segment from the contact to the disc only starts or stops touching the surface
// where it grazes a polygon vertex, is tangent to a circle, or runs along the contact's own
// tangent; between such critical directions it is free throughout or blocked throughout. So
// the shortest free direction is the best one itself, an end of the interval, or a critical
// direction nudged off its obstacle by kGoalNudge: testing those in order of path length finds
// it, to within kGoalNudge of direction.
#ifndef FOOTHOLD_CORE_KSTEP_GOAL_DIRECTIONS_H_
#define FOOTHOLD_CORE_KSTEP_GOAL_DIRECTIONS_H_

#include <vector>

#include "core/geometry/surface.h"
#include "core/kstep/angles.h"
#include "core/kstep/map.h"

namespace foothold::kstep {

inline constexpr double kGoalNudge = 1e-7;  // radians

// Candidate direction angles, shortest path first; empty if the cone misses the disc.
// Whether each is free is left to the caller (it tests them lazily, best first).
std::vector<double> IntoGoalDirections(const geometry::Surface& surface,
                                       const geometry::SurfacePoint& contact, const Goal& goal,
                                       const AngleWindow& cone);

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_GOAL_DIRECTIONS_H_
