#include "core/kstep/trajectory_set.h"

#include <algorithm>
#include <bit>
#include <functional>
#include <utility>

#include "core/kstep/angles.h"
#include "core/kstep/array.h"
#include "core/kstep/run_sort.h"

namespace foothold::kstep {
namespace {

constexpr int kPointsPerChunk = 4;

// Calls visit(i, j) for every free pair in row order (i ascending, then j), one set bit at
// a time.
template <typename Visit>
void ForEachFreePair(const FreePairs& pairs, Visit visit) {
  const std::vector<uint64_t>& words = pairs.words();
  int i = 0;
  for (size_t w = 0; w < words.size(); ++w) {
    for (uint64_t bits = words[w]; bits != 0; bits &= bits - 1) {
      const int64_t index = 64 * static_cast<int64_t>(w) + std::countr_zero(bits);
      while (pairs.RowStart(i + 1) <= index) ++i;
      visit(i, static_cast<int>(index - pairs.RowStart(i)) + i + 1);
    }
  }
}

}  // namespace

std::size_t TrajectorySet::memory_bytes() const {
  return HeldBytes(trajectories) + out_begin.capacity() * sizeof(int32_t) + HeldBytes(by_angle) +
         HeldBytes(by_angle_value);
}

std::size_t TrajectoryLinks::ScratchBytes(int64_t trajectories) {
  // reverse and arrival_position, then the arrivals' skip list (one more), the costs by
  // position and the layer list (assignment.cc); 64 bytes of alignment each.
  const std::size_t per_trajectory = 4 + 4 + 4 + 8 + 4;
  return static_cast<std::size_t>(trajectories) * per_trajectory + 4 + 5 * 64;
}

TrajectorySet MakeTrajectorySet(const std::vector<geometry::SurfacePoint>& points,
                                const FreePairs& pairs, WorkerTeam& team, TrajectoryLinks* links) {
  const int n = static_cast<int>(points.size());
  TrajectorySet set;
  set.out_begin.assign(n + 1, 0);
  std::vector<int32_t> degree(n, 0);
  ForEachFreePair(pairs, [&](int i, int j) {
    ++degree[i];
    ++degree[j];
  });
  for (int i = 0; i < n; ++i) set.out_begin[i + 1] = set.out_begin[i] + degree[i];
  const int32_t size = set.out_begin[n];
  set.trajectories.resize(size);  // the map's largest array (16 bytes per trajectory)
  links->reverse.resize(size);
  std::vector<int32_t> fill(set.out_begin.begin(), set.out_begin.end() - 1);
  // Visiting rows in ascending i appends, to each point's list, first the lower partners
  // (from earlier rows) then the higher ones: every list ends up sorted by `to`.
  ForEachFreePair(pairs, [&](int i, int j) {
    const int32_t forward = fill[i]++, backward = fill[j]++;
    set.trajectories[forward] = Trajectory{i, j, kUnreachable, 0.0f};
    set.trajectories[backward] = Trajectory{j, i, kUnreachable, 0.0f};
    links->reverse[forward] = backward;
    links->reverse[backward] = forward;
  });

  // Per point, (angle, id) sorted by value: no indirection in the comparisons. Far ends in
  // surface order sweep the angle in a few runs (run_sort.h).
  set.by_angle.resize(size);
  set.by_angle_value.resize(size);
  links->arrival_position.resize(size);
  links->arrival_angle.resize(size);
  team.Run(NumPointChunks(n, kPointsPerChunk), [&](int64_t chunk, int) {
    const PointRange range = PointChunk(chunk, n, kPointsPerChunk);
    std::vector<std::pair<double, int32_t>> sorted, scratch;
    std::vector<std::size_t> bounds;
    for (int i = range.first; i < range.last; ++i) {
      const int32_t first = set.out_begin[i], last = set.out_begin[i + 1];
      sorted.resize(last - first);
      const geometry::Vec2 from = points[i].position;
      for (int32_t id = first; id < last; ++id) {
        sorted[id - first] = {DirectionAngle(points[set.trajectories[id].to].position - from), id};
      }
      SortRuns(sorted, scratch, bounds, std::less<>());
      for (int32_t x = first; x < last; ++x) {
        const auto [angle, id] = sorted[x - first];
        set.by_angle_value[x] = angle;
        set.by_angle[x] = id;
        // Into the far end's arrival slot (each written once, by this point alone).
        const int32_t slot = links->reverse[id];
        links->arrival_position[slot] = x;
        links->arrival_angle[slot] = angle;
      }
    }
  });
  return set;
}

}  // namespace foothold::kstep
