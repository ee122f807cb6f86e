#include "surface_shape.h"

#include <cmath>

#include "text/quote.h"

namespace foothold::render {
namespace {

constexpr const char* kSolidFill = "#b9b4a8";
constexpr const char* kFreeFill = "#fbfaf6";
constexpr const char* kLineColour = "#3b3a36";

std::vector<Point> Points(const v1::Polyline& line) {
  std::vector<Point> points;
  for (const v1::Vec2& p : line.points()) points.push_back({p.x(), p.y()});
  return points;
}

// A polygon or profile: at least `min` points.
absl::StatusOr<SurfaceLoop> LineLoop(SurfaceLoop loop, const v1::Polyline& line, std::size_t min,
                                     const std::string& where) {
  loop.points = Points(line);
  if (loop.points.size() < min) {
    return absl::InvalidArgumentError(where + " has fewer than " + std::to_string(min) + " points");
  }
  return loop;
}

// The loop, or InvalidArgument naming it (`where`) when it cannot be drawn.
absl::StatusOr<SurfaceLoop> LoopFromProto(const v1::SurfaceLoop& l, const std::string& where) {
  SurfaceLoop loop;
  loop.free_inside = l.free_inside();
  switch (l.shape_case()) {
    case v1::SurfaceLoop::kPolygon:
      loop.kind = SurfaceLoop::Kind::kPolygon;
      return LineLoop(loop, l.polygon(), 3, where + ".polygon");
    case v1::SurfaceLoop::kProfile:
      loop.kind = SurfaceLoop::Kind::kProfile;
      return LineLoop(loop, l.profile(), 2, where + ".profile");
    case v1::SurfaceLoop::kCircle:
      loop.kind = SurfaceLoop::Kind::kCircle;
      loop.center = {l.circle().center().x(), l.circle().center().y()};
      loop.radius = l.circle().radius();
      if (!(loop.radius > 0)) {
        return absl::InvalidArgumentError(where + ".circle.radius must be positive");
      }
      return loop;
    case v1::SurfaceLoop::SHAPE_NOT_SET:
      break;
  }
  return absl::InvalidArgumentError(where + " has no polygon, circle or profile");
}

// Unit normal to the right of the direction a -> b (a profile's solid side).
Point RightNormal(Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double n = std::hypot(dx, dy);
  if (n == 0) return {0, -1};
  return {dy / n, -dx / n};
}

}  // namespace

bool SurfaceShape::HasProfile() const {
  for (const SurfaceLoop& l : loops) {
    if (l.kind == SurfaceLoop::Kind::kProfile) return true;
  }
  return false;
}

absl::StatusOr<SurfaceShape> SurfaceShapeFromProto(const v1::Surface& surface) {
  if (surface.geometry().loops().empty()) {
    return absl::InvalidArgumentError("surface " + QuoteText(surface.name()) +
                                      " came without its geometry (from an older footholdd?)");
  }
  SurfaceShape shape;
  shape.name = surface.name();
  for (int i = 0; i < surface.geometry().loops_size(); ++i) {
    absl::StatusOr<SurfaceLoop> loop =
        LoopFromProto(surface.geometry().loops(i), "geometry.loops[" + std::to_string(i) + "]");
    if (!loop.ok()) return loop.status();
    shape.loops.push_back(std::move(*loop));
  }
  return shape;
}

Box Bounds(const SurfaceShape& s) {
  Box b;
  for (const SurfaceLoop& l : s.loops) {
    if (l.kind == SurfaceLoop::Kind::kCircle) {
      b.Add(Point{l.center.x - l.radius, l.center.y - l.radius});
      b.Add(Point{l.center.x + l.radius, l.center.y + l.radius});
    }
    for (const Point& p : l.points) b.Add(p);
  }
  return b;
}

void DrawSurface(XmlWriter& svg, const Viewport& view, const SurfaceShape& s, double solid_depth) {
  svg.Open("g", {{"class", "surface"}, {"data-name", s.name}});
  // Outside every room is solid: paint the panel grey first when there is a room.
  bool has_room = false;
  for (const SurfaceLoop& l : s.loops) {
    has_room = has_room || (l.kind != SurfaceLoop::Kind::kProfile && l.free_inside);
  }
  if (has_room) {
    const Box& w = view.world();
    svg.Empty("rect", {{"x", Num(view.X(w.xmin))},
                       {"y", Num(view.Y(w.ymax))},
                       {"width", Num(view.Length(w.width()))},
                       {"height", Num(view.Length(w.height()))},
                       {"fill", kSolidFill}});
  }
  // Rooms before obstacles, so an obstacle inside a room is painted over it.
  for (int pass = 0; pass < 2; ++pass) {
    for (const SurfaceLoop& l : s.loops) {
      if (l.kind == SurfaceLoop::Kind::kProfile || l.free_inside != (pass == 0)) continue;
      const char* fill = l.free_inside ? kFreeFill : kSolidFill;
      const Attrs style = {{"fill", fill}, {"stroke", kLineColour}, {"stroke-width", "1.5"}};
      if (l.kind == SurfaceLoop::Kind::kCircle) {
        Attrs a = {{"cx", Num(view.X(l.center.x))},
                   {"cy", Num(view.Y(l.center.y))},
                   {"r", Num(view.Length(l.radius))}};
        a.insert(a.end(), style.begin(), style.end());
        svg.Empty("circle", a);
      } else {
        Attrs a = {{"points", view.Points(l.points)}};
        a.insert(a.end(), style.begin(), style.end());
        svg.Empty("polygon", a);
      }
    }
  }
  for (const SurfaceLoop& l : s.loops) {
    if (l.kind != SurfaceLoop::Kind::kProfile) continue;
    // The solid below the ground line: the line, then back along it pushed to the solid side.
    const std::size_t n = l.points.size();
    std::vector<Point> solid = l.points;
    const Point end_normal = RightNormal(l.points[n - 2], l.points[n - 1]);
    const Point start_normal = RightNormal(l.points[0], l.points[1]);
    solid.push_back({l.points[n - 1].x + end_normal.x * solid_depth,
                     l.points[n - 1].y + end_normal.y * solid_depth});
    solid.push_back({l.points[0].x + start_normal.x * solid_depth,
                     l.points[0].y + start_normal.y * solid_depth});
    svg.Empty("polygon", {{"points", view.Points(solid)}, {"fill", kSolidFill}});
    svg.Empty("polyline", {{"points", view.Points(l.points)},
                           {"fill", "none"},
                           {"stroke", kLineColour},
                           {"stroke-width", "1.5"}});
  }
  svg.Close();
}

}  // namespace foothold::render
