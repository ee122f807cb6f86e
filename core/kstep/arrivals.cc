#include "core/kstep/arrivals.h"

#include <algorithm>
#include <numeric>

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

}  // namespace

Arrivals::Arrivals(const BounceLimits& bounce, const TrajectorySet& set,
                   const std::vector<int32_t>& rank) {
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

std::pair<int32_t, int32_t> Arrivals::Containing(int point, double angle) {
  const int32_t end = begin_[point + 1];
  first_cursor_ = Gallop(hi_, first_cursor_, end, [&](double hi) { return hi < angle; });
  last_cursor_ = Gallop(lo_, std::max(last_cursor_, first_cursor_), end,
                        [&](double lo) { return lo <= angle; });
  return {first_cursor_, last_cursor_};
}

}  // namespace foothold::kstep
