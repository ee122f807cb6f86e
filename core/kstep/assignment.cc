#include "core/kstep/assignment.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

#include "core/kstep/arrivals.h"
#include "core/kstep/goal_disc.h"

namespace foothold::kstep {
namespace {

constexpr int kPointsPerChunk = 4;

// A layer of the sweep as bitmaps over by_angle positions (so reading it back yields it
// sorted, grouped by departure point), one per worker, merged when read.
class LayerBits {
 public:
  LayerBits(int workers, int32_t size)
      : words_(workers, std::vector<uint64_t>((size + 63) / 64, 0)) {}
  void Set(int worker, int32_t position) {
    words_[worker][position >> 6] |= uint64_t{1} << (position & 63);
  }
  // Stores the set positions in order in `out` and clears them.
  void MoveTo(Array<int32_t>& out) {
    out.clear();
    for (size_t w = 0; w < words_[0].size(); ++w) {
      uint64_t bits = 0;
      for (std::vector<uint64_t>& mine : words_) {
        bits |= mine[w];
        mine[w] = 0;
      }
      for (; bits != 0; bits &= bits - 1) {
        out.push_back(static_cast<int32_t>(64 * w) + std::countr_zero(bits));
      }
    }
  }

 private:
  std::vector<std::vector<uint64_t>> words_;
};

// The sweep's state. It works on by_angle positions, where a point's departures lie side by
// side; costs go back to trajectory ids at the end. A trajectory's k is its layer's, written
// to the trajectory when the layer is complete, so the sweep keeps only costs.
struct Sweep {
  const std::vector<geometry::SurfacePoint>& points;
  const TrajectorySet& set;
  Arrivals& arrivals;
  Array<double>& cost;  // per position; written once a trajectory is assigned
  LayerBits& next_layer;
};

// Per worker: the departures of a group unrolled around the circle (angle, cost), and the
// sliding-window minimum over them as unrolled indices.
struct Scratch {
  std::vector<double> unrolled_angle, unrolled_cost;
  std::vector<int32_t> window_min;
  int64_t assigned = 0;
};

// Fills s.unrolled_* with the departures of `group` (m by_angle positions at `point`, in
// angle order) on the unrolled circle. Only those within the span of the open arrivals'
// windows (from the first open one, which has the lowest window, to the last arrival) can
// be chosen or matter to the sliding minimum (one left of every window is dropped before
// any window reads it): the middle copy, the top of the lower one, the bottom of the upper.
void UnrollDepartures(const Sweep& c, int point, int32_t first_open, const int32_t* group,
                      int32_t m, Scratch& s) {
  const double span_lo = c.arrivals.lo(point, first_open);
  const double span_hi = c.arrivals.hi(point, c.arrivals.end(point) - 1);
  s.unrolled_angle.clear();
  s.unrolled_cost.clear();
  const double* angles = c.set.by_angle_value.data();
  for (int copy = 0; copy < 3; ++copy) {
    // Angles rise along the group: the kept ones of each copy are one stretch of it.
    const int32_t* first = std::partition_point(
        group, group + m, [&](int32_t x) { return UnrolledAngle(angles[x], copy) < span_lo; });
    const int32_t* last = std::partition_point(
        first, group + m, [&](int32_t x) { return UnrolledAngle(angles[x], copy) <= span_hi; });
    for (const int32_t* g = first; g < last; ++g) {
      s.unrolled_angle.push_back(UnrolledAngle(angles[*g], copy));
      s.unrolled_cost.push_back(c.cost[*g]);
    }
  }
}

// Assigns the next layer: the unassigned arrivals at `point` reachable from the m departures
// of this layer at that point (`group`), with their costs. Open arrivals are visited in
// window order; the departures up to the window's top enter a sliding minimum and those below
// its bottom leave it, so a non-empty window gives the least successor cost. Its contents
// depend only on the window's ends, not on which arrivals were visited before: an arrival
// whose window is empty is jumped over together with every one whose window ends below the
// next departure.
void AssignAtPoint(const Sweep& c, int point, const int32_t* group, int32_t m, int worker,
                   Scratch& s) {
  Arrivals& arrivals = c.arrivals;
  const int32_t end = arrivals.end(point);
  // Arrivals before the first open one are all assigned: nothing to do below it.
  const int32_t first_open = arrivals.NextUnassigned(arrivals.begin(point), end);
  if (first_open == end) return;
  UnrollDepartures(c, point, first_open, group, m, s);
  const int32_t unrolled = static_cast<int32_t>(s.unrolled_angle.size());
  const geometry::Vec2& here = c.points[point].position;
  int32_t next_to_add = 0;
  s.window_min.clear();
  size_t head = 0;
  for (int32_t x = first_open; x < end;) {
    const double hi = arrivals.hi(point, x), lo = arrivals.lo(point, x);
    while (next_to_add < unrolled && s.unrolled_angle[next_to_add] <= hi) {
      while (s.window_min.size() > head &&
             s.unrolled_cost[s.window_min.back()] >= s.unrolled_cost[next_to_add]) {
        s.window_min.pop_back();
      }
      s.window_min.push_back(next_to_add++);
    }
    while (head < s.window_min.size() && s.unrolled_angle[s.window_min[head]] < lo) ++head;
    if (head < s.window_min.size()) {
      const int32_t position = arrivals.position(x);
      c.cost[position] =
          (here - c.points[arrivals.from(x)].position).norm() + s.unrolled_cost[s.window_min[head]];
      arrivals.MarkAssigned(x);
      c.next_layer.Set(worker, position);
      ++s.assigned;
      x = arrivals.NextUnassigned(x + 1, end);
      continue;
    }
    // Every departure so far is below this window; later windows start no lower.
    if (next_to_add == unrolled) break;
    const int32_t reaching = arrivals.FirstReaching(point, x + 1, s.unrolled_angle[next_to_add]);
    x = arrivals.NextUnassigned(reaching, end);
  }
}

// One layer on the team; returns the number assigned.
int64_t AssignLayer(const Sweep& c, const Array<int32_t>& layer, WorkerTeam& team,
                    std::vector<Scratch>& scratch) {
  const int n = c.set.num_points();
  for (Scratch& s : scratch) s.assigned = 0;
  team.Run(NumPointChunks(n, kPointsPerChunk), [&](int64_t chunk, int worker) {
    const PointRange range = PointChunk(chunk, n, kPointsPerChunk);
    auto group = std::lower_bound(layer.begin(), layer.end(), c.set.out_begin[range.first]);
    for (int point = range.first; point < range.last && group != layer.end(); ++point) {
      auto group_end = group;
      while (group_end != layer.end() && *group_end < c.set.out_begin[point + 1]) ++group_end;
      const int32_t m = static_cast<int32_t>(group_end - group);
      if (m > 0) AssignAtPoint(c, point, &*group, m, worker, scratch[worker]);
      group = group_end;
    }
  });
  int64_t assigned = 0;
  for (const Scratch& s : scratch) assigned += s.assigned;
  return assigned;
}

// Whether the segment's bounding box, or else its line, keeps clear of the disc by more than
// rounding could blur: then SegmentEntryDistance finds no entry, and need not be asked. (Its
// square root of a near-zero discriminant, a ray almost tangent to the disc, can move the
// entry by about sqrt(epsilon) times the coordinates' size; `slack` is far above that. A line
// farther than radius + slack from the centre makes that discriminant, r^2 minus the squared
// distance, negative by more than 2 r slack + slack^2, far beyond its rounding.)
bool ClearOfGoal(const geometry::Vec2& a, const geometry::Vec2& b, const Goal& goal, double slack) {
  const double reach = goal.radius + slack;
  if (std::min(a.x(), b.x()) > goal.center.x() + reach ||
      std::max(a.x(), b.x()) < goal.center.x() - reach ||
      std::min(a.y(), b.y()) > goal.center.y() + reach ||
      std::max(a.y(), b.y()) < goal.center.y() - reach) {
    return true;
  }
  const geometry::Vec2 d = b - a, to_centre = goal.center - a;
  const double cross = d.x() * to_centre.y() - d.y() * to_centre.x();  // distance times |d|
  return cross * cross > reach * reach * d.squaredNorm();
}

// Layer 0: the trajectories that enter the goal, k = 0 and cost the entry distance; visited
// as arrivals, point by point, so each is marked in its own point's skip list.
void AssignLayerZero(const Sweep& c, const Goal& goal, WorkerTeam& team) {
  const int n = c.set.num_points();
  double scale = goal.radius + goal.center.cwiseAbs().maxCoeff();
  for (const geometry::SurfacePoint& p : c.points) {
    scale = std::max(scale, p.position.cwiseAbs().maxCoeff());
  }
  const double slack = 1e-5 * (1.0 + scale);
  team.Run(NumPointChunks(n, kPointsPerChunk), [&](int64_t chunk, int worker) {
    const PointRange range = PointChunk(chunk, n, kPointsPerChunk);
    for (int point = range.first; point < range.last; ++point) {
      const geometry::Vec2& b = c.points[point].position;
      for (int32_t x = c.arrivals.begin(point); x < c.arrivals.end(point); ++x) {
        const geometry::Vec2& a = c.points[c.arrivals.from(x)].position;
        if (ClearOfGoal(a, b, goal, slack)) continue;
        const std::optional<double> entry = SegmentEntryDistance(a, b, goal);
        if (!entry) continue;
        const int32_t position = c.arrivals.position(x);
        c.cost[position] = *entry;
        c.arrivals.MarkAssigned(x);
        c.next_layer.Set(worker, position);
      }
    }
  });
}

// k of a complete layer into its trajectories (by_angle positions, ascending), on the team.
void StoreLayerK(const Array<int32_t>& layer, int k, TrajectorySet& set, WorkerTeam& team) {
  constexpr int64_t kPerChunk = 4096;
  const int64_t size = static_cast<int64_t>(layer.size());
  team.Run((size + kPerChunk - 1) / kPerChunk, [&](int64_t chunk, int) {
    const int64_t last = std::min(size, (chunk + 1) * kPerChunk);
    for (int64_t i = chunk * kPerChunk; i < last; ++i) {
      set.trajectories[set.by_angle[layer[i]]].k = k;
    }
  });
}

// Costs from by_angle positions to trajectory ids (a permutation within each point's
// range): rounded into the trajectories, exact into cost_by_id (size |T|); 0 where
// unreachable, whose cost the sweep never wrote.
void StoreCostsById(const Array<double>& cost, TrajectorySet& set, WorkerTeam& team,
                    Array<double>& cost_by_id) {
  const int n = set.num_points();
  team.Run(NumPointChunks(n, kPointsPerChunk), [&](int64_t chunk, int) {
    const PointRange range = PointChunk(chunk, n, kPointsPerChunk);
    for (int32_t x = set.out_begin[range.first]; x < set.out_begin[range.last]; ++x) {
      const int32_t id = set.by_angle[x];
      const double c = set.trajectories[id].k == kUnreachable ? 0.0 : cost[x];
      set.trajectories[id].cost_to_go = static_cast<float>(c);
      cost_by_id[id] = c;
    }
  });
}

}  // namespace

absl::StatusOr<AssignmentResult> AssignKSteps(const std::vector<geometry::SurfacePoint>& points,
                                              const BounceLimits& bounce, const Goal& goal,
                                              TrajectorySet& set, TrajectoryLinks links,
                                              WorkerTeam& team, BuildProgress& progress,
                                              double begin, double end) {
  const int32_t size = set.size();
  AssignmentResult result;
  ScratchArena* arena = links.scratch;
  Array<double> cost = ScratchArray<double>(arena);
  cost.resize(size);
  Arrivals arrivals(bounce, set, std::move(links), team);
  if (absl::Status status = progress.CheckStop(); !status.ok()) return status;

  LayerBits next_layer(team.size(), size);
  const Sweep sweep{points, set, arrivals, cost, next_layer};
  AssignLayerZero(sweep, goal, team);
  Array<int32_t> layer = ScratchArray<int32_t>(arena);
  layer.reserve(size);  // once: growing it would fault fresh memory in layer after layer
  next_layer.MoveTo(layer);
  int64_t assigned = static_cast<int64_t>(layer.size());
  std::vector<Scratch> scratch(team.size());
  for (int at = 0; !layer.empty(); ++at) {
    if (absl::Status status = progress.CheckStop(); !status.ok()) return status;
    result.k_max = at;
    StoreLayerK(layer, at, set, team);
    assigned += AssignLayer(sweep, layer, team, scratch);
    progress.Report(begin, end, size > 0 ? static_cast<double>(assigned) / size : 1.0);
    next_layer.MoveTo(layer);
  }
  result.num_unreachable = static_cast<int>(size - assigned);
  // The arrivals' window centres are done with: their memory takes the costs by id.
  result.cost_to_go = std::move(arrivals).TakeWindowCentres();
  StoreCostsById(cost, set, team, result.cost_to_go);
  return result;
}

}  // namespace foothold::kstep
