// The arrivals at each discretised point, in the order the assignment sweeps them.
//
// Arrivals (trajectories ending at a point) are sorted by their reachability window; both
// window ends are then non-decreasing, so the arrivals whose window contains a given
// departure angle form a contiguous run, found by galloping forward as angles grow. A skip
// list over the still unassigned arrivals lets each be visited once.
#ifndef FOOTHOLD_CORE_KSTEP_ARRIVALS_H_
#define FOOTHOLD_CORE_KSTEP_ARRIVALS_H_

#include <cstdint>
#include <utility>
#include <vector>

#include "core/kstep/trajectory_set.h"

namespace foothold::kstep {

// Arrivals at every point sorted by window, with a skip list over the unassigned ones.
class Arrivals {
 public:
  // `rank` is each trajectory's position in set.by_angle (where its angle is).
  Arrivals(const BounceLimits& bounce, const TrajectorySet& set, const std::vector<int32_t>& rank);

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
  std::pair<int32_t, int32_t> Containing(int point, double angle);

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

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_ARRIVALS_H_
