// The one JSON surface format of Foothold (both planners), and its validation.
//
//   {"name": "thesis-room",
//    "loops": [{"polygon": [[0,0],[10,0],[10,5],[0,5]], "free": "inside"},
//              {"circle": {"center": [5,2.5], "radius": 1.5}, "free": "outside"},
//              {"profile": [[-5,0],[5,0]]}],            // open ground, free space on the left
//    "friction": 0.6, "theta_max_deg": 15}               // defaults; a loop may carry its own
//
// Errors are InvalidArgument with one message naming the problem and where it is
// ("loops[1].circle.radius must be positive, got -1").
#ifndef FOOTHOLD_CORE_GEOMETRY_SURFACE_JSON_H_
#define FOOTHOLD_CORE_GEOMETRY_SURFACE_JSON_H_

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"

namespace foothold::geometry {

// Parse and validate a surface document.
absl::StatusOr<Surface> ParseSurfaceJson(std::string_view text);

// Validate loops given in any orientation (polygons in either vertex order; circles and
// polygons carry free_inside; profiles are taken as given: free space on the left), orient
// them, and build the surface. Checks: finite coordinates, at least 3 distinct polygon
// vertices, no zero-length edge, simple polygons, positive radius, no two loops crossing or
// touching, friction >= 0, 0 <= theta_max < 90 deg, and non-empty free space.
absl::StatusOr<Surface> MakeSurface(std::string name, std::vector<Loop> loops);

// Canonical JSON of a validated surface (oriented loops, every field explicit, fixed number
// formatting): equal surfaces give equal bytes, so it is what storage hashes.
std::string SurfaceToJson(const Surface& surface);

}  // namespace foothold::geometry

#endif  // FOOTHOLD_CORE_GEOMETRY_SURFACE_JSON_H_
