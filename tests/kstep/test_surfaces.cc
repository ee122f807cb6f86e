#include "tests/kstep/test_surfaces.h"

#include <cstdlib>
#include <iostream>

#include "core/geometry/surface_json.h"

namespace foothold::kstep::testing {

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
