#include "tests/kstep/test_surfaces.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>

#include "absl/strings/str_format.h"
#include "core/geometry/surface_json.h"
#include "core/kstep/angles.h"

namespace foothold::kstep::testing {

// Random star-shaped rooms with a triangular obstacle and random deviation limits: no
// symmetry, no convexity, no nice numbers.
std::vector<std::pair<geometry::Surface, MapParams>> RandomRooms(int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::pair<geometry::Surface, MapParams>> out;
  while (static_cast<int>(out.size()) < count) {
    const int corners = 5 + static_cast<int>(unit(rng) * 5);
    std::string room;
    for (int c = 0; c < corners; ++c) {
      const double angle = 2 * kPi * (c + 0.3 * unit(rng)) / corners;
      const double radius = 3.0 + 2.0 * unit(rng);
      room += absl::StrFormat("%s[%.6f,%.6f]", c ? "," : "", radius * std::cos(angle),
                              radius * std::sin(angle));
    }
    const geometry::Vec2 centre(unit(rng) - 0.5, unit(rng) - 0.5);
    std::string obstacle;
    for (int c = 0; c < 3; ++c) {
      const double angle = 2 * kPi * (c + 0.2 * unit(rng)) / 3;
      const double radius = 0.5 + 0.5 * unit(rng);
      obstacle +=
          absl::StrFormat("%s[%.6f,%.6f]", c ? "," : "", centre.x() + radius * std::cos(angle),
                          centre.y() + radius * std::sin(angle));
    }
    const std::string json = absl::StrFormat(
        R"({"name": "random", "friction": 0.5, "theta_max_deg": %.4f, "loops": [
             {"polygon": [%s], "free": "inside"},
             {"polygon": [%s], "free": "outside", "theta_max_deg": %.4f}]})",
        5.0 + 25.0 * unit(rng), room, obstacle, 5.0 + 25.0 * unit(rng));
    absl::StatusOr<geometry::Surface> surface = geometry::ParseSurfaceJson(json);
    if (!surface.ok()) continue;
    MapParams params;
    params.ds = surface->total_length() / 55.0;
    params.goal.radius = 0.3;
    do {
      params.goal.center = geometry::Vec2(6 * unit(rng) - 3, 6 * unit(rng) - 3);
    } while (surface->SignedDistance(params.goal.center) < 0.5);
    out.emplace_back(*std::move(surface), params);
  }
  return out;
}

geometry::Surface ParseOrDie(std::string_view json) {
  absl::StatusOr<geometry::Surface> surface = geometry::ParseSurfaceJson(json);
  if (!surface.ok()) {
    std::cerr << "test surface does not parse: " << surface.status() << "\n";
    std::abort();
  }
  return *std::move(surface);
}

const geometry::Surface& ThesisRoom() {
  static const geometry::Surface* surface = new geometry::Surface(ParseOrDie(kThesisRoomJson));
  return *surface;
}

const geometry::Surface& LRoom() {
  static const geometry::Surface* surface = new geometry::Surface(ParseOrDie(kLRoomJson));
  return *surface;
}

MapParams ThesisParams(double ds) {
  MapParams params;
  params.ds = ds;
  params.goal = ThesisGoal();
  return params;
}

Map BuildOrDie(const geometry::Surface& surface, const MapParams& params) {
  absl::StatusOr<Map> map = Map::Build(surface, params);
  if (!map.ok()) {
    std::cerr << "test map does not build: " << map.status() << "\n";
    std::abort();
  }
  return *std::move(map);
}

}  // namespace foothold::kstep::testing
