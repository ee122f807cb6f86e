#include "core/kstep/assignment.h"

#include <algorithm>
#include <bit>
#include <numeric>

#include "core/kstep/goal_disc.h"

namespace foothold::kstep {
namespace {

// First position in [from, end) where `pred` fails, given that it holds on a prefix:
// exponential then binary search, O(log distance).
template <typename Pred>
int32_t Gallop(const std::vector<double>& values, int32_t from, int32_t end, Pred pred) {
  if (from >= end || !pred(values[from])) return from;
  int32_t known_true = from;
  for (int32_t step = 1;; step *= 2) {
    const int32_t probe = known_true + step;
    if (probe >= end || !pred(values[probe])) {
      const auto first = values.begin() + known_true + 1;
      const auto last = values.begin() + std::min(probe, end);
      return static_cast<int32_t>(std::partition_point(first, last, pred) - values.begin());
    }
    known_true = probe;
  }
}

// Arrivals at every point sorted by window, with a skip list over the unassigned ones.
class Arrivals {
 public:
  // `rank` is each trajectory's position in set.by_angle (where its angle is).
  Arrivals(const BounceLimits& bounce, const TrajectorySet& set, const std::vector<int32_t>& rank) {
    const int n = set.num_points();
    const int32_t size = set.size();
    begin_.assign(n + 1, 0);
    for (const Trajectory& t : set.trajectories) ++begin_[t.to + 1];
    for (int i = 0; i < n; ++i) begin_[i + 1] += begin_[i];
    id_.resize(size);
    std::vector<int32_t> fill(begin_.begin(), begin_.end() - 1);
    for (int32_t id = 0; id < size; ++id) id_[fill[set.trajectories[id].to]++] = id;

    // Sorting by (lo, hi) makes both ends non-decreasing: they are the same reflected angle
    // shifted by the point's one theta, and rounding is monotone.
    struct Arrival {
      double lo, hi;
      int32_t id;
      bool operator<(const Arrival& o) const {
        if (lo != o.lo) return lo < o.lo;
        if (hi != o.hi) return hi < o.hi;
        return id < o.id;
      }
    };
    std::vector<Arrival> sorted(size);
    for (int32_t x = 0; x < size; ++x) {
      const int32_t id = id_[x];
      const AngleWindow window =
          ArrivalWindow(bounce, set.trajectories[id], set.by_angle_value[rank[id]]);
      sorted[x] = {window.lo, window.hi, id};
    }
    for (int i = 0; i < n; ++i) {
      std::sort(sorted.begin() + begin_[i], sorted.begin() + begin_[i + 1]);
    }
    lo_.resize(size);
    hi_.resize(size);
    position_.resize(size);
    for (int32_t x = 0; x < size; ++x) {
      id_[x] = sorted[x].id;
      lo_[x] = sorted[x].lo;
      hi_[x] = sorted[x].hi;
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

  // Arrivals at `point` whose window contains `angle`: positions [first, last). Angles must
  // come in non-decreasing order per point between Restart() calls: both ends only move
  // forward, so they are found by galloping from where they were.
  void Restart(int point) {
    first_cursor_ = begin_[point];
    last_cursor_ = begin_[point];
  }
  std::pair<int32_t, int32_t> Containing(int point, double angle) {
    const int32_t end = begin_[point + 1];
    first_cursor_ = Gallop(hi_, first_cursor_, end, [&](double hi) { return hi < angle; });
    last_cursor_ = Gallop(lo_, std::max(last_cursor_, first_cursor_), end,
                          [&](double lo) { return lo <= angle; });
    return {first_cursor_, last_cursor_};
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
  int32_t first_cursor_ = 0;
  int32_t last_cursor_ = 0;
};

}  // namespace

absl::StatusOr<AssignmentResult> AssignKSteps(const std::vector<geometry::SurfacePoint>& points,
                                              const BounceLimits& bounce,
                                              const Goal& goal, TrajectorySet& set,
                                              BuildProgress& progress, double begin, double end) {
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
