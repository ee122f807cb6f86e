// Arc-length discretisation of a surface's closed loops (the set S of thesis 5.3.1).
//
// Convention: each closed loop of length L gets n = ceil(L / ds) points (at least 1) at local
// arc length s = m * L / n, m = 0 .. n-1, starting at the loop's own start (a polygon's first
// vertex, a circle's centre + (r, 0)). The spacing L / n <= ds is thus stretched evenly so the
// closing gap equals the others. A relative slack of 1e-12 keeps L / ds that is an integer up
// to rounding (30 / 0.1) from gaining a point. Points are numbered loop after loop, in
// surface order. Open profiles get no points: the map lives on closed loops only.
#ifndef FOOTHOLD_CORE_KSTEP_DISCRETIZE_H_
#define FOOTHOLD_CORE_KSTEP_DISCRETIZE_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"

namespace foothold::kstep {

// Number of points per loop (0 for open profiles), without building them: callers check
// memory before allocating. InvalidArgument for a bad ds or a surface with no closed loop;
// ResourceExhausted when ds is so small that a count would not even fit an integer.
absl::StatusOr<std::vector<int64_t>> CountPointsPerLoop(const geometry::Surface& surface,
                                                        double ds);

// The points themselves, for counts from CountPointsPerLoop.
std::vector<geometry::SurfacePoint> DiscretizeLoops(const geometry::Surface& surface,
                                                    const std::vector<int64_t>& counts);

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_DISCRETIZE_H_
