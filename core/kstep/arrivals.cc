#include "core/kstep/arrivals.h"

#include <algorithm>
#include <functional>
#include <numeric>
#include <utility>

#include "core/kstep/run_sort.h"

namespace foothold::kstep {
namespace {

constexpr int kPointsPerChunk = 4;

// First position in [from, end) where `pred` fails, given that it holds on a prefix:
// exponential then binary search, O(log distance).
template <typename Pred>
int32_t Gallop(const Array<double>& values, int32_t from, int32_t end, Pred pred) {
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

// Sorted by window (lo, hi, id), as ReachWindow computes the ends. Both ends are the same
// reflected angle shifted by the point's one theta, and rounding is monotone: then both are
// non-decreasing.
struct Arrival {
  double reflected;
  int32_t id;
  int32_t position;  // of the trajectory in by_angle
  int32_t from;
};

struct ByWindow {
  double theta;
  bool operator()(const Arrival& a, const Arrival& b) const {
    const double a_lo = a.reflected - theta, b_lo = b.reflected - theta;
    if (a_lo != b_lo) return a_lo < b_lo;
    const double a_hi = a.reflected + theta, b_hi = b.reflected + theta;
    if (a_hi != b_hi) return a_hi < b_hi;
    return a.id < b.id;
  }
};

}  // namespace

Arrivals::Arrivals(const BounceLimits& bounce, const TrajectorySet& set, TrajectoryLinks links,
                   WorkerTeam& team)
    : begin_(set.out_begin),  // as many arrivals as departures at every point
      theta_(bounce.theta),
      // Built in place of the links, a point's range at a time: no fresh memory to fault in.
      position_(std::move(links.arrival_position)),
      from_(std::move(links.reverse)),
      reflected_(std::move(links.arrival_angle)),
      next_unassigned_(ScratchArray<int32_t>(links.scratch)) {
  const int n = set.num_points();
  const int32_t size = set.size();
  next_unassigned_.resize(size + 1);
  team.Run(NumPointChunks(n, kPointsPerChunk), [&](int64_t chunk, int) {
    const PointRange range = PointChunk(chunk, n, kPointsPerChunk);
    std::vector<Arrival> sorted, scratch;
    std::vector<std::size_t> bounds;
    for (int point = range.first; point < range.last; ++point) {
      const int32_t first = begin_[point], last = begin_[point + 1];
      sorted.resize(last - first);
      // The arrivals at `point` are its departures flown backwards, in its own id range
      // (MakeTrajectorySet's arrival slots); in surface order their reflected angles run
      // in a few stretches.
      for (int32_t slot = first; slot < last; ++slot) {
        // reflected_, from_ and position_ still hold the links here: angle, reverse, position.
        sorted[last - 1 - slot] = {ReflectedAngle(reflected_[slot], bounce.mirror[point]),
                                   from_[slot], position_[slot], set.trajectories[slot].to};
      }
      SortRuns(sorted, scratch, bounds, ByWindow{bounce.theta[point]});
      for (int32_t x = first; x < last; ++x) {
        const Arrival& a = sorted[x - first];
        position_[x] = a.position;
        from_[x] = a.from;
        reflected_[x] = a.reflected;
        next_unassigned_[x] = x;
      }
    }
  });
  next_unassigned_[size] = size;
}

int32_t Arrivals::FirstReaching(int point, int32_t from, double angle) const {
  const double theta = theta_[point];
  return Gallop(reflected_, from, end(point),
                [&](double reflected) { return reflected + theta < angle; });
}

}  // namespace foothold::kstep
