// Surfaces and maps shared by the k-step tests.
#ifndef FOOTHOLD_TESTS_KSTEP_TEST_SURFACES_H_
#define FOOTHOLD_TESTS_KSTEP_TEST_SURFACES_H_

#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "core/geometry/surface.h"
#include "core/kstep/map.h"

namespace foothold::kstep::testing {

// The thesis room (deploy/surfaces/thesis-room.json): 10 x 5 with a circle r = 1.5 at the
// centre, theta_max 15 degrees.
inline constexpr std::string_view kThesisRoomJson = R"({
  "name": "thesis-room",
  "loops": [
    {"polygon": [[0,0],[10,0],[10,5],[0,5]], "free": "inside"},
    {"circle": {"center": [5,2.5], "radius": 1.5}, "free": "outside"}
  ],
  "friction": 0.6,
  "theta_max_deg": 15
})";

// A non-convex L-shaped room (listed clockwise) with a triangular obstacle and per-loop
// deviation limits, so nothing about the map can lean on symmetry or convexity.
inline constexpr std::string_view kLRoomJson = R"({
  "name": "l-room",
  "loops": [
    {"polygon": [[0,0],[0,6],[4,6],[4,3],[8,3],[8,0]], "free": "inside", "theta_max_deg": 20},
    {"polygon": [[1.5,1],[3,1.2],[2.1,2.4]], "free": "outside", "theta_max_deg": 35}
  ],
  "friction": 0.5,
  "theta_max_deg": 20
})";

geometry::Surface ParseOrDie(std::string_view json);
const geometry::Surface& ThesisRoom();
const geometry::Surface& LRoom();

// Goals used throughout: the thesis-room goal sits in the right-hand corridor.
inline Goal ThesisGoal() { return Goal{geometry::Vec2(8.5, 1.0), 0.4}; }
inline Goal LRoomGoal() { return Goal{geometry::Vec2(1.0, 5.0), 0.35}; }

MapParams ThesisParams(double ds);

// Random star-shaped rooms with a triangular obstacle, random per-loop deviation limits and a
// random goal: no symmetry, no convexity, no nice numbers. About 55 points each.
std::vector<std::pair<geometry::Surface, MapParams>> RandomRooms(int count, uint32_t seed);
Map BuildOrDie(const geometry::Surface& surface, const MapParams& params);

}  // namespace foothold::kstep::testing

#endif  // FOOTHOLD_TESTS_KSTEP_TEST_SURFACES_H_
