// The thesis's algorithm done the slow, obvious way, as a reference for the fast map.
//
// Reachability is tested pair by pair with acos of unit vectors (not the map's angle
// windows), k-step numbers and costs come from Bellman-Ford relaxation to a fixed point (not
// the map's layered sweep). O(N^3) and more: small instances only.
#ifndef FOOTHOLD_TESTS_KSTEP_NAIVE_MAP_H_
#define FOOTHOLD_TESTS_KSTEP_NAIVE_MAP_H_

#include <optional>
#include <utility>
#include <vector>

#include "core/geometry/surface.h"
#include "core/kstep/map.h"

namespace foothold::kstep::testing {

struct NaiveMap {
  std::vector<std::pair<int, int>> trajectories;  // (from, to), sorted
  std::vector<int> k;                             // kUnreachable when none
  std::vector<double> cost;
  // Pairs (incoming id, outgoing id) whose deviation is within 1e-9 rad of theta: where the
  // reference and the map may legitimately round differently.
  int num_near_ties = 0;
};

// Points and thetas are taken from `map` (the discretisation is tested separately).
NaiveMap BuildNaiveMap(const geometry::Surface& surface, const Map& map);

// Distance along [a, b] to the first point of the closed disc, computed by bisection-free
// closed form independent of the map's.
std::optional<double> NaiveDiscEntry(const geometry::Vec2& a, const geometry::Vec2& b,
                                     const Goal& goal);

}  // namespace foothold::kstep::testing

#endif  // FOOTHOLD_TESTS_KSTEP_NAIVE_MAP_H_
