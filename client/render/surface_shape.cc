#include "surface_shape.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace foothold::render {
namespace {

using nlohmann::json;

constexpr const char* kSolidFill = "#b9b4a8";
constexpr const char* kFreeFill = "#fbfaf6";
constexpr const char* kLineColour = "#3b3a36";

absl::StatusOr<Point> ParsePoint(const json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
    return absl::InvalidArgumentError(where + " must be a point [x, y]");
  }
  return Point{v[0].get<double>(), v[1].get<double>()};
}

absl::StatusOr<std::vector<Point>> ParsePoints(const json& v, const std::string& where,
                                               std::size_t min) {
  if (!v.is_array() || v.size() < min) {
    return absl::InvalidArgumentError(where + " must be a list of at least " + std::to_string(min) +
                                      " points");
  }
  std::vector<Point> pts;
  for (std::size_t i = 0; i < v.size(); ++i) {
    absl::StatusOr<Point> p = ParsePoint(v[i], where + "[" + std::to_string(i) + "]");
    if (!p.ok()) return p.status();
    pts.push_back(*p);
  }
  return pts;
}

absl::StatusOr<SurfaceLoop> ParseLoop(const json& v, const std::string& where) {
  if (!v.is_object()) return absl::InvalidArgumentError(where + " must be an object");
  SurfaceLoop loop;
  const std::string free =
      v.contains("free") && v["free"].is_string() ? v["free"].get<std::string>() : "inside";
  loop.free_inside = free != "outside";
  if (v.contains("profile")) {
    loop.kind = SurfaceLoop::Kind::kProfile;
    absl::StatusOr<std::vector<Point>> pts = ParsePoints(v["profile"], where + ".profile", 2);
    if (!pts.ok()) return pts.status();
    loop.points = std::move(*pts);
  } else if (v.contains("polygon")) {
    loop.kind = SurfaceLoop::Kind::kPolygon;
    absl::StatusOr<std::vector<Point>> pts = ParsePoints(v["polygon"], where + ".polygon", 3);
    if (!pts.ok()) return pts.status();
    loop.points = std::move(*pts);
  } else if (v.contains("circle") && v["circle"].is_object()) {
    loop.kind = SurfaceLoop::Kind::kCircle;
    const json& c = v["circle"];
    absl::StatusOr<Point> centre = ParsePoint(c.value("center", json()), where + ".circle.center");
    if (!centre.ok()) return centre.status();
    if (!c.contains("radius") || !c["radius"].is_number() || !(c["radius"].get<double>() > 0)) {
      return absl::InvalidArgumentError(where + ".circle.radius must be a positive number");
    }
    loop.center = *centre;
    loop.radius = c["radius"].get<double>();
  } else {
    return absl::InvalidArgumentError(where + " has no polygon, circle or profile");
  }
  return loop;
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

absl::StatusOr<SurfaceShape> ParseSurfaceShape(std::string_view text) {
  const json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) {
    return absl::InvalidArgumentError("surface document is not a JSON object");
  }
  if (!doc.contains("loops") || !doc["loops"].is_array() || doc["loops"].empty()) {
    return absl::InvalidArgumentError("surface document has no loops");
  }
  SurfaceShape shape;
  if (doc.contains("name") && doc["name"].is_string()) shape.name = doc["name"];
  for (std::size_t i = 0; i < doc["loops"].size(); ++i) {
    absl::StatusOr<SurfaceLoop> loop =
        ParseLoop(doc["loops"][i], "loops[" + std::to_string(i) + "]");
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
