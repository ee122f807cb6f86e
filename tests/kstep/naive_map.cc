#include "tests/kstep/naive_map.h"

#include <cmath>
#include <limits>

#include "tests/kstep/plan_checker.h"

namespace foothold::kstep::testing {

using geometry::Vec2;

std::optional<double> NaiveDiscEntry(const Vec2& a, const Vec2& b, const Goal& goal) {
  const Vec2 d = b - a;
  const double length = d.norm();
  // Closest point of the segment to the centre.
  const double u = std::clamp((goal.center - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  const double miss = (a + u * d - goal.center).norm();
  if (miss > goal.radius) return std::nullopt;
  if ((a - goal.center).norm() <= goal.radius) return 0.0;
  // Back off from the closest point along the segment to the circle.
  const double half_chord = std::sqrt(goal.radius * goal.radius - miss * miss);
  return u * length - half_chord;
}

NaiveMap BuildNaiveMap(const geometry::Surface& surface, const Map& map) {
  const auto& points = map.points();
  const int n = static_cast<int>(points.size());
  NaiveMap naive;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i != j && surface.SegmentInFreeSpace(points[i].position, points[j].position)) {
        naive.trajectories.emplace_back(i, j);
      }
    }
  }
  const int size = static_cast<int>(naive.trajectories.size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  naive.k.assign(size, kUnreachable);
  naive.cost.assign(size, kInf);

  // Successor lists by brute force over all pairs of trajectories.
  std::vector<std::vector<int>> leaving(n);
  for (int o = 0; o < size; ++o) leaving[naive.trajectories[o].first].push_back(o);
  std::vector<std::vector<int>> successors(size);
  for (int e = 0; e < size; ++e) {
    const auto [p, i] = naive.trajectories[e];
    const double theta = map.theta_at(i);
    for (int o : leaving[i]) {
      const int j = naive.trajectories[o].second;
      const double deviation =
          DeviationFromReflection(points[i].position - points[p].position, points[i].normal,
                                  points[j].position - points[i].position);
      if (std::abs(deviation - theta) < 1e-9) ++naive.num_near_ties;
      if (deviation <= theta) successors[e].push_back(o);
    }
  }

  for (int e = 0; e < size; ++e) {
    const auto [a, b] = naive.trajectories[e];
    if (auto entry = NaiveDiscEntry(points[a].position, points[b].position, map.params().goal)) {
      naive.k[e] = 0;
      naive.cost[e] = *entry;
    }
  }
  // Bellman-Ford on (k, cost) pairs, compared lexicographically.
  for (bool changed = true; changed;) {
    changed = false;
    for (int e = 0; e < size; ++e) {
      if (naive.k[e] == 0) continue;
      const auto [a, b] = naive.trajectories[e];
      const double length = (points[b].position - points[a].position).norm();
      for (int o : successors[e]) {
        if (naive.k[o] == kUnreachable) continue;
        const int k = naive.k[o] + 1;
        const double cost = length + naive.cost[o];
        if (naive.k[e] == kUnreachable || k < naive.k[e] ||
            (k == naive.k[e] && cost < naive.cost[e])) {
          naive.k[e] = k;
          naive.cost[e] = cost;
          changed = true;
        }
      }
    }
  }
  return naive;
}

}  // namespace foothold::kstep::testing
