#include "core/kstep/assignment.h"

#include <algorithm>
#include <numeric>

#include "core/kstep/goal_disc.h"

namespace foothold::kstep {
namespace {

// Arrivals at every point sorted by window, with a skip list over the unassigned ones.
class Arrivals {
 public:
  Arrivals(const std::vector<geometry::SurfacePoint>& points, const std::vector<double>& theta,
           const TrajectorySet& set) {
    const int n = set.num_points();
    const int32_t size = set.size();
    begin_.assign(n + 1, 0);
    for (const Trajectory& t : set.trajectories) ++begin_[t.to + 1];
    for (int i = 0; i < n; ++i) begin_[i + 1] += begin_[i];
    id_.resize(size);
    std::vector<int32_t> fill(begin_.begin(), begin_.end() - 1);
    for (int32_t id = 0; id < size; ++id) id_[fill[set.trajectories[id].to]++] = id;

    std::vector<AngleWindow> window(size);
    for (int32_t id = 0; id < size; ++id) {
      window[id] = ArrivalWindow(points, theta, set.trajectories[id]);
    }
    for (int i = 0; i < n; ++i) {
      // Sorting by (lo, hi) makes both ends non-decreasing: they are the same reflected angle
      // shifted by the point's one theta, and rounding is monotone.
      std::sort(id_.begin() + begin_[i], id_.begin() + begin_[i + 1], [&](int32_t a, int32_t b) {
        if (window[a].lo != window[b].lo) return window[a].lo < window[b].lo;
        if (window[a].hi != window[b].hi) return window[a].hi < window[b].hi;
        return a < b;
      });
    }
    lo_.resize(size);
    hi_.resize(size);
    position_.resize(size);
    for (int32_t x = 0; x < size; ++x) {
      lo_[x] = window[id_[x]].lo;
      hi_[x] = window[id_[x]].hi;
      position_[id_[x]] = x;
    }
    next_unassigned_.resize(size + 1);
    std::iota(next_unassigned_.begin(), next_unassigned_.end(), 0);
  }

  int32_t begin(int point) const { return begin_[point]; }
  int32_t end(int point) const { return begin_[point + 1]; }
  int32_t id(int32_t x) const { return id_[x]; }
  double lo(int32_t x) const { return lo_[x]; }
  double hi(int32_t x) const { return hi_[x]; }

  // Arrivals at `point` whose window contains `angle`: positions [first, last).
  std::pair<int32_t, int32_t> Containing(int point, double angle) const {
    const int32_t b = begin_[point];
    const int32_t e = begin_[point + 1];
    // Cheap reject: lo and hi are non-decreasing, so these bound every window at the point.
    if (b == e || angle < lo_[b] || angle > hi_[e - 1]) return {0, 0};
    const int32_t first = static_cast<int32_t>(
        std::partition_point(hi_.begin() + b, hi_.begin() + e,
                             [&](double hi) { return hi < angle; }) -
        hi_.begin());
    const int32_t last = static_cast<int32_t>(
        std::partition_point(lo_.begin() + first, lo_.begin() + e,
                             [&](double lo) { return lo <= angle; }) -
        lo_.begin());
    return {first, last};
  }

  void MarkAssigned(int32_t x) { next_unassigned_[x] = x + 1; }
  void MarkAssignedById(int32_t id) { MarkAssigned(position_[id]); }

  // Smallest unassigned position >= x (path halving keeps repeated skips cheap).
  int32_t NextUnassigned(int32_t x) {
    while (next_unassigned_[x] != x) {
      next_unassigned_[x] = next_unassigned_[next_unassigned_[x]];
      x = next_unassigned_[x];
    }
    return x;
  }

 private:
  std::vector<int32_t> begin_;
  std::vector<int32_t> id_;
  std::vector<double> lo_;
  std::vector<double> hi_;
  std::vector<int32_t> position_;
  std::vector<int32_t> next_unassigned_;
};

}  // namespace

absl::StatusOr<AssignmentResult> AssignKSteps(const std::vector<geometry::SurfacePoint>& points,
                                              const std::vector<double>& theta,
                                              const Goal& goal, TrajectorySet& set,
                                              BuildProgress& progress, double begin, double end) {
  const int32_t size = set.size();
  AssignmentResult result;
  result.cost_to_go.assign(size, 0.0);
  std::vector<double>& cost = result.cost_to_go;
  Arrivals arrivals(points, theta, set);

  std::vector<int32_t> layer;
  for (int32_t id = 0; id < size; ++id) {
    Trajectory& t = set.trajectories[id];
    const std::optional<double> entry =
        SegmentEntryDistance(points[t.from].position, points[t.to].position, goal);
    if (!entry) continue;
    t.k = 0;
    cost[id] = *entry;
    arrivals.MarkAssignedById(id);
    layer.push_back(id);
  }

  // Position of every trajectory in set.by_angle: sorting a layer by it groups the layer by
  // departure point, in angle order.
  std::vector<int32_t> rank(size);
  for (int32_t x = 0; x < size; ++x) rank[set.by_angle[x]] = x;

  int32_t assigned = static_cast<int32_t>(layer.size());
  std::vector<int32_t> next_layer;
  std::vector<int32_t> window_min;  // sliding-window minimum, as unrolled indices
  int k = 0;
  while (!layer.empty()) {
    if (absl::Status status = progress.CheckCancelled(); !status.ok()) return status;
    result.k_max = k;
    std::sort(layer.begin(), layer.end(),
              [&](int32_t a, int32_t b) { return rank[a] < rank[b]; });
    next_layer.clear();
    for (size_t group_begin = 0; group_begin < layer.size();) {
      const int point = set.trajectories[layer[group_begin]].from;
      size_t group_end = group_begin;
      while (group_end < layer.size() && set.trajectories[layer[group_end]].from == point) {
        ++group_end;
      }
      const int32_t m = static_cast<int32_t>(group_end - group_begin);
      const int32_t* group = layer.data() + group_begin;
      group_begin = group_end;
      if (arrivals.begin(point) == arrivals.end(point)) continue;

      // The layer's departures from `point`, unrolled three times around the circle.
      auto unrolled_angle = [&](int32_t u) {
        return UnrolledAngle(set.by_angle_value[rank[group[u % m]]], u / m);
      };
      auto unrolled_cost = [&](int32_t u) { return cost[group[u % m]]; };

      int32_t next_to_add = 0;
      bool inconsistent = false;
      window_min.clear();
      size_t window_head = 0;
      auto assign_run = [&](int32_t first, int32_t last) {
        for (int32_t x = arrivals.NextUnassigned(first); x < last;
             x = arrivals.NextUnassigned(x + 1)) {
          while (next_to_add < 3 * m && unrolled_angle(next_to_add) <= arrivals.hi(x)) {
            while (window_min.size() > window_head &&
                   unrolled_cost(window_min.back()) >= unrolled_cost(next_to_add)) {
              window_min.pop_back();
            }
            window_min.push_back(next_to_add++);
          }
          while (window_head < window_min.size() &&
                 unrolled_angle(window_min[window_head]) < arrivals.lo(x)) {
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
                     unrolled_cost(window_min[window_head]);
          arrivals.MarkAssigned(x);
          next_layer.push_back(id);
        }
      };

      // Each departure selects the arrivals whose window contains it; runs come in
      // non-decreasing order, so overlapping ones merge on the fly.
      int32_t run_first = 0;
      int32_t run_last = 0;
      for (int32_t u = 0; u < 3 * m; ++u) {
        const auto [first, last] = arrivals.Containing(point, unrolled_angle(u));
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
    assigned += static_cast<int32_t>(next_layer.size());
    progress.Report(begin, end, size > 0 ? static_cast<double>(assigned) / size : 1.0);
    layer.swap(next_layer);
    ++k;
  }

  result.num_unreachable = size - assigned;
  for (int32_t id = 0; id < size; ++id) {
    set.trajectories[id].cost_to_go = static_cast<float>(cost[id]);
  }
  return result;
}

}  // namespace foothold::kstep
