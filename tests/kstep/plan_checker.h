// An independent check of a plan against the physics of chapter 5, written without any
// core/kstep internals: it uses only the surface and the map parameters.
#ifndef FOOTHOLD_TESTS_KSTEP_PLAN_CHECKER_H_
#define FOOTHOLD_TESTS_KSTEP_PLAN_CHECKER_H_

#include <gtest/gtest.h>

#include "core/geometry/surface.h"
#include "core/kstep/map.h"

namespace foothold::kstep::testing {

// Angle slack for float rounding only (the plan's directions are recomputed from its points).
inline constexpr double kAngleRoundingEps = 1e-9;

// Angle between the mirror reflection of `incoming` about `normal` and `outgoing`, by acos.
double DeviationFromReflection(const geometry::Vec2& incoming, const geometry::Vec2& normal,
                               const geometry::Vec2& outgoing);

// A feasible plan from (start, direction) must: start at `start`; have its first contact where
// the start ray first meets the surface (or, with 0 contacts, reach the goal before the
// surface); have every contact on the surface and every bounce within theta_max of the
// reflection; keep every segment in free space; end inside or on the goal disc; and report
// contacts == points - 2 and length == the sum of its segment lengths.
::testing::AssertionResult CheckPlan(const geometry::Surface& surface, const MapParams& params,
                                     const geometry::Vec2& start, const geometry::Vec2& direction,
                                     const Plan& plan);

}  // namespace foothold::kstep::testing

#endif  // FOOTHOLD_TESTS_KSTEP_PLAN_CHECKER_H_
