#include "core/kstep/assignment.h"

#include <algorithm>
#include <bit>

#include "core/kstep/arrivals.h"
#include "core/kstep/goal_disc.h"

namespace foothold::kstep {

absl::StatusOr<AssignmentResult> AssignKSteps(const std::vector<geometry::SurfacePoint>& points,
                                              const BounceLimits& bounce, const Goal& goal,
                                              TrajectorySet& set, BuildProgress& progress,
                                              double begin, double end) {
  const int32_t size = set.size();
  AssignmentResult result;
  result.cost_to_go.assign(size, 0.0);
  std::vector<double>& cost = result.cost_to_go;

  // Position of every trajectory in set.by_angle. Layers are kept as sorted positions, which
  // groups them by departure point, in angle order.
  std::vector<int32_t> rank(size);
  for (int32_t x = 0; x < size; ++x) rank[set.by_angle[x]] = x;
  Arrivals arrivals(bounce, set, rank);

  std::vector<int32_t> layer;
  for (int32_t id = 0; id < size; ++id) {
    Trajectory& t = set.trajectories[id];
    const std::optional<double> entry =
        SegmentEntryDistance(points[t.from].position, points[t.to].position, goal);
    if (!entry) continue;
    t.k = 0;
    cost[id] = *entry;
    arrivals.MarkAssignedById(id);
    layer.push_back(rank[id]);
  }
  std::sort(layer.begin(), layer.end());

  int32_t assigned = static_cast<int32_t>(layer.size());
  // The next layer as a bitmap over by_angle positions: reading it back yields it sorted.
  std::vector<uint64_t> next_layer((size + 63) / 64, 0);
  int32_t next_layer_size = 0;
  // Per group: the layer's departures unrolled three times around the circle (angle, cost),
  // and the sliding-window minimum over them as unrolled indices.
  std::vector<double> unrolled_angle, unrolled_cost;
  std::vector<int32_t> window_min;
  int k = 0;
  while (!layer.empty()) {
    if (absl::Status status = progress.CheckCancelled(); !status.ok()) return status;
    result.k_max = k;
    next_layer_size = 0;
    int point = 0;
    for (size_t group_begin = 0; group_begin < layer.size();) {
      while (set.out_begin[point + 1] <= layer[group_begin]) ++point;
      size_t group_end = group_begin;
      while (group_end < layer.size() && layer[group_end] < set.out_begin[point + 1]) ++group_end;
      const int32_t m = static_cast<int32_t>(group_end - group_begin);
      const int32_t* group = layer.data() + group_begin;
      group_begin = group_end;
      if (arrivals.begin(point) == arrivals.end(point)) continue;

      unrolled_angle.resize(3 * m);
      unrolled_cost.resize(3 * m);
      for (int copy = 0; copy < 3; ++copy) {
        for (int32_t g = 0; g < m; ++g) {
          unrolled_angle[copy * m + g] = UnrolledAngle(set.by_angle_value[group[g]], copy);
          unrolled_cost[copy * m + g] = cost[set.by_angle[group[g]]];
        }
      }

      int32_t next_to_add = 0;
      bool inconsistent = false;
      window_min.clear();
      size_t window_head = 0;
      auto assign_run = [&](int32_t first, int32_t last) {
        for (int32_t x = arrivals.NextUnassigned(first); x < last;
             x = arrivals.NextUnassigned(x + 1)) {
          while (next_to_add < 3 * m && unrolled_angle[next_to_add] <= arrivals.hi(x)) {
            while (window_min.size() > window_head &&
                   unrolled_cost[window_min.back()] >= unrolled_cost[next_to_add]) {
              window_min.pop_back();
            }
            window_min.push_back(next_to_add++);
          }
          while (window_head < window_min.size() &&
                 unrolled_angle[window_min[window_head]] < arrivals.lo(x)) {
            ++window_head;
          }
          // x lies in a run, so some departure of this layer is in its window.
          if (window_head == window_min.size()) {
            inconsistent = true;
            return;
          }
          const int32_t id = arrivals.id(x);
          Trajectory& t = set.trajectories[id];
          t.k = k + 1;
          cost[id] = (points[t.to].position - points[t.from].position).norm() +
                     unrolled_cost[window_min[window_head]];
          arrivals.MarkAssigned(x);
          next_layer[rank[id] >> 6] |= uint64_t{1} << (rank[id] & 63);
          ++next_layer_size;
        }
      };

      // Each departure selects the arrivals whose window contains it; runs come in
      // non-decreasing order, so overlapping ones merge on the fly.
      int32_t run_first = 0;
      int32_t run_last = 0;
      arrivals.Restart(point);
      for (int32_t u = 0; u < 3 * m; ++u) {
        const auto [first, last] = arrivals.Containing(point, unrolled_angle[u]);
        if (first >= last) continue;
        if (run_first < run_last && first <= run_last) {
          run_last = std::max(run_last, last);
          continue;
        }
        if (run_first < run_last) assign_run(run_first, run_last);
        run_first = first;
        run_last = last;
      }
      if (run_first < run_last) assign_run(run_first, run_last);
      if (inconsistent) {
        return absl::InternalError("k-step assignment found an arrival with no successor");
      }
    }
    assigned += next_layer_size;
    progress.Report(begin, end, size > 0 ? static_cast<double>(assigned) / size : 1.0);
    layer.clear();
    for (size_t w = 0; w < next_layer.size(); ++w) {
      for (uint64_t bits = next_layer[w]; bits != 0; bits &= bits - 1) {
        layer.push_back(static_cast<int32_t>(64 * w) + std::countr_zero(bits));
      }
      next_layer[w] = 0;
    }
    ++k;
  }

  result.num_unreachable = size - assigned;
  for (int32_t id = 0; id < size; ++id) {
    set.trajectories[id].cost_to_go = static_cast<float>(cost[id]);
  }
  return result;
}

}  // namespace foothold::kstep
