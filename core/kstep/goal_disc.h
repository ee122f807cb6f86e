// The goal disc: validation against the surface, and where a path first enters it.
#ifndef FOOTHOLD_CORE_KSTEP_GOAL_DISC_H_
#define FOOTHOLD_CORE_KSTEP_GOAL_DISC_H_

#include <optional>

#include "absl/status/status.h"
#include "core/geometry/surface.h"
#include "core/kstep/map.h"

namespace foothold::kstep {

// OK if the goal is finite, has a positive radius and the whole closed disc lies strictly
// in free space (so no surface point is inside it).
absl::Status ValidateGoal(const geometry::Surface& surface, const Goal& goal);

// Distance along the unit `direction` from `origin` to where the ray first meets the closed
// disc; 0 if the origin is already inside; nullopt if it misses.
std::optional<double> RayEntryDistance(const geometry::Vec2& origin,
                                       const geometry::Vec2& direction, const Goal& goal);

// Distance from a along the segment [a, b] to where it first meets the closed disc, or
// nullopt if the segment does not meet it.
std::optional<double> SegmentEntryDistance(const geometry::Vec2& a, const geometry::Vec2& b,
                                           const Goal& goal);

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_GOAL_DISC_H_
