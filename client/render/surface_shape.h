// A registered surface as the client draws it, read from the geometry the server sends with it
// (v1::SurfaceGeometry; the client parses no surface JSON): polygons, circles (each with its
// free side) and open ground profiles (free space on the left).
#ifndef FOOTHOLD_CLIENT_RENDER_SURFACE_SHAPE_H_
#define FOOTHOLD_CLIENT_RENDER_SURFACE_SHAPE_H_

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "foothold/v1/registry.pb.h"
#include "svg.h"

namespace foothold::render {

struct SurfaceLoop {
  enum class Kind { kPolygon, kCircle, kProfile };
  Kind kind = Kind::kPolygon;
  std::vector<Point> points;  // polygon and profile vertices
  Point center;               // circle
  double radius = 0.0;
  bool free_inside = true;  // closed loops: free space inside (a room) or outside (an obstacle)
};

struct SurfaceShape {
  std::string name;
  std::vector<SurfaceLoop> loops;
  bool HasProfile() const;
};

// InvalidArgument naming the loop ("geometry.loops[1].circle.radius ...") when one cannot be
// drawn, or naming the surface when it came without geometry.
absl::StatusOr<SurfaceShape> SurfaceShapeFromProto(const v1::Surface& surface);

// The box around every loop (circles whole, profiles by their vertices).
Box Bounds(const SurfaceShape& s);

// Draws the surface into `view`'s panel: solid material grey, free space light, the contact
// line dark. A profile's solid side (right of its direction of travel) is filled to
// `solid_depth` metres beyond the line, so it reaches the panel's edge.
void DrawSurface(XmlWriter& svg, const Viewport& view, const SurfaceShape& s, double solid_depth);

}  // namespace foothold::render

#endif  // FOOTHOLD_CLIENT_RENDER_SURFACE_SHAPE_H_
