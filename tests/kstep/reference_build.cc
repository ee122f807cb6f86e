#include "tests/kstep/reference_build.h"

#include <algorithm>
#include <bit>
#include <numeric>
#include <optional>
#include <utility>

#include "core/kstep/angles.h"
#include "core/kstep/goal_disc.h"
#include "core/kstep/map_data.h"
#include "core/kstep/successor_index.h"
#include "core/kstep/trajectory_set.h"

namespace foothold::kstep::reference {
namespace {

TrajectorySet MakeTrajectorySet(const std::vector<geometry::SurfacePoint>& points,
                                const FreePairs& pairs) {
  const int n = static_cast<int>(points.size());
  TrajectorySet set;
  set.out_begin.assign(n + 1, 0);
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
  for_each_free_pair([&](int i, int j) {
    set.trajectories[fill[i]++] = Trajectory{i, j, kUnreachable, 0.0f};
    set.trajectories[fill[j]++] = Trajectory{j, i, kUnreachable, 0.0f};
  });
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

class Arrivals {
 public:
  Arrivals(const BounceLimits& bounce, const TrajectorySet& set, const std::vector<int32_t>& rank) {
    const int n = set.num_points();
    const int32_t size = set.size();
    begin_.assign(n + 1, 0);
    for (const Trajectory& t : set.trajectories) ++begin_[t.to + 1];
    for (int i = 0; i < n; ++i) begin_[i + 1] += begin_[i];
    id_.resize(size);
    std::vector<int32_t> fill(begin_.begin(), begin_.end() - 1);
    for (int32_t id = 0; id < size; ++id) id_[fill[set.trajectories[id].to]++] = id;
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

struct Assignment {
  std::vector<double> cost_to_go;
  int k_max = -1;
  int num_unreachable = 0;
};

// One layer of the sweep: assigns k + 1 to the arrivals reachable from `layer`.
bool AssignLayer(const std::vector<geometry::SurfacePoint>& points, TrajectorySet& set,
                 const std::vector<int32_t>& rank, Arrivals& arrivals,
                 const std::vector<int32_t>& layer, int k, std::vector<double>& cost,
                 std::vector<uint64_t>& next_layer, int32_t& next_layer_size) {
  std::vector<double> unrolled_angle, unrolled_cost;
  std::vector<int32_t> window_min;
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
    if (inconsistent) return false;
  }
  return true;
}

absl::StatusOr<Assignment> AssignKSteps(const std::vector<geometry::SurfacePoint>& points,
                                        const BounceLimits& bounce, const Goal& goal,
                                        TrajectorySet& set) {
  const int32_t size = set.size();
  Assignment result;
  result.cost_to_go.assign(size, 0.0);
  std::vector<double>& cost = result.cost_to_go;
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
  std::vector<uint64_t> next_layer((size + 63) / 64, 0);
  int k = 0;
  while (!layer.empty()) {
    result.k_max = k;
    int32_t next_layer_size = 0;
    if (!AssignLayer(points, set, rank, arrivals, layer, k, cost, next_layer, next_layer_size)) {
      return absl::InternalError("k-step assignment found an arrival with no successor");
    }
    assigned += next_layer_size;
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

}  // namespace

FreePairs ReferenceFreePairs(const geometry::Surface& surface,
                             const std::vector<geometry::SurfacePoint>& points) {
  const int n = static_cast<int>(points.size());
  FreePairs pairs(n);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (surface.SegmentInFreeSpace(points[i].position, points[j].position)) pairs.Set(i, j);
    }
  }
  return pairs;
}

absl::StatusOr<ReferenceMap> BuildReference(const geometry::Surface& surface,
                                            const MapParams& params, bool list_successors) {
  absl::StatusOr<std::unique_ptr<internal::MapData>> data =
      internal::PrepareMapData(surface, params, BuildOptions{}.max_bytes);
  if (!data.ok()) return data.status();
  const internal::MapData& prepared = **data;
  ReferenceMap out;
  out.pairs = ReferenceFreePairs(prepared.surface, prepared.points);
  TrajectorySet set = MakeTrajectorySet(prepared.points, out.pairs);
  absl::StatusOr<Assignment> assignment =
      AssignKSteps(prepared.points, prepared.bounce, params.goal, set);
  if (!assignment.ok()) return assignment.status();
  const SuccessorIndex successors(set, assignment->cost_to_go);
  if (list_successors) out.best_successor.resize(set.trajectories.size());
  for (int32_t id = 0; list_successors && id < set.size(); ++id) {
    const Trajectory& t = set.trajectories[id];
    out.best_successor[id] = -1;
    if (t.k <= 0) continue;
    const double angle =
        DirectionAngle(prepared.points[t.to].position - prepared.points[t.from].position);
    out.best_successor[id] = successors.Best(t.to, ArrivalWindow(prepared.bounce, t, angle));
  }
  out.trajectories = std::move(set.trajectories);
  out.out_begin = std::move(set.out_begin);
  out.by_angle = std::move(set.by_angle);
  out.by_angle_value = std::move(set.by_angle_value);
  out.cost_to_go = std::move(assignment->cost_to_go);
  out.k_max = assignment->k_max;
  out.num_unreachable = assignment->num_unreachable;
  return out;
}

}  // namespace foothold::kstep::reference
