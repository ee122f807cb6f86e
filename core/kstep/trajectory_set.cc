#include "core/kstep/trajectory_set.h"

#include <algorithm>
#include <utility>

#include "core/kstep/angles.h"

namespace foothold::kstep {

std::size_t TrajectorySet::memory_bytes() const {
  return trajectories.capacity() * sizeof(Trajectory) + out_begin.capacity() * sizeof(int32_t) +
         by_angle.capacity() * sizeof(int32_t) + by_angle_value.capacity() * sizeof(double);
}

TrajectorySet MakeTrajectorySet(const std::vector<geometry::SurfacePoint>& points,
                                const FreePairs& pairs) {
  const int n = static_cast<int>(points.size());
  TrajectorySet set;
  set.out_begin.assign(n + 1, 0);
  // Every free pair gives both directions; row i of the triangle walks j ascending.
  // Walks the triangle bit by bit in row order, calling visit(i, j) for each free pair.
  auto for_each_free_pair = [&](auto visit) {
    const std::vector<uint64_t>& words = pairs.words();
    int64_t index = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j, ++index) {
        if ((words[static_cast<size_t>(index >> 6)] >> (index & 63)) & 1u) visit(i, j);
      }
    }
  };
  std::vector<int32_t> degree(n, 0);
  for_each_free_pair([&](int i, int j) {
    ++degree[i];
    ++degree[j];
  });
  for (int i = 0; i < n; ++i) set.out_begin[i + 1] = set.out_begin[i] + degree[i];
  set.trajectories.resize(set.out_begin[n]);
  std::vector<int32_t> fill(set.out_begin.begin(), set.out_begin.end() - 1);
  // Visiting rows in ascending i appends, to each point's list, first the lower partners
  // (from earlier rows) then the higher ones: every list ends up sorted by `to`.
  for_each_free_pair([&](int i, int j) {
    set.trajectories[fill[i]++] = Trajectory{i, j, kUnreachable, 0.0f};
    set.trajectories[fill[j]++] = Trajectory{j, i, kUnreachable, 0.0f};
  });

  // Sort (angle, id) by value per point: no indirection in the comparisons.
  std::vector<std::pair<double, int32_t>> by_angle(set.trajectories.size());
  for (size_t id = 0; id < set.trajectories.size(); ++id) {
    const Trajectory& t = set.trajectories[id];
    by_angle[id] = {DirectionAngle(points[t.to].position - points[t.from].position),
                    static_cast<int32_t>(id)};
  }
  for (int i = 0; i < n; ++i) {
    std::sort(by_angle.begin() + set.out_begin[i], by_angle.begin() + set.out_begin[i + 1]);
  }
  set.by_angle.resize(by_angle.size());
  set.by_angle_value.resize(by_angle.size());
  for (size_t x = 0; x < by_angle.size(); ++x) {
    set.by_angle_value[x] = by_angle[x].first;
    set.by_angle[x] = by_angle[x].second;
  }
  return set;
}

}  // namespace foothold::kstep
