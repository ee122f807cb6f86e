#include "core/kstep/trajectory_set.h"

#include <algorithm>
#include <numeric>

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
  std::vector<int32_t> degree(n, 0);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (pairs.Get(i, j)) {
        ++degree[i];
        ++degree[j];
      }
    }
  }
  for (int i = 0; i < n; ++i) set.out_begin[i + 1] = set.out_begin[i] + degree[i];
  set.trajectories.resize(set.out_begin[n]);
  std::vector<int32_t> fill(set.out_begin.begin(), set.out_begin.end() - 1);
  // Visiting rows in ascending i appends, to each point's list, first the lower partners
  // (from earlier rows) then the higher ones: every list ends up sorted by `to`.
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (!pairs.Get(i, j)) continue;
      set.trajectories[fill[i]++] = Trajectory{i, j, kUnreachable, 0.0f};
      set.trajectories[fill[j]++] = Trajectory{j, i, kUnreachable, 0.0f};
    }
  }

  std::vector<double> angle(set.trajectories.size());
  for (size_t id = 0; id < set.trajectories.size(); ++id) {
    const Trajectory& t = set.trajectories[id];
    angle[id] = DirectionAngle(points[t.to].position - points[t.from].position);
  }
  set.by_angle.resize(set.trajectories.size());
  std::iota(set.by_angle.begin(), set.by_angle.end(), 0);
  for (int i = 0; i < n; ++i) {
    std::sort(set.by_angle.begin() + set.out_begin[i], set.by_angle.begin() + set.out_begin[i + 1],
              [&](int32_t a, int32_t b) {
                return angle[a] != angle[b] ? angle[a] < angle[b] : a < b;
              });
  }
  set.by_angle_value.resize(set.by_angle.size());
  for (size_t x = 0; x < set.by_angle.size(); ++x) set.by_angle_value[x] = angle[set.by_angle[x]];
  return set;
}

}  // namespace foothold::kstep
