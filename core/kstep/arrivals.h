// The arrivals at each discretised point, in the order the assignment sweeps them.
//
// Arrivals (trajectories ending at a point) are sorted by their reachability window; both
// window ends are then non-decreasing, so a sweep over them in order meets the departures in
// angle order too, and can jump (galloping) over arrivals whose window ends before the next
// departure. A skip list over the still unassigned arrivals lets each be visited once.
//
// Threads: construction runs on a team. Afterwards the arrivals of different points are
// disjoint: one thread per point may sweep and mark them at the same time.
#ifndef FOOTHOLD_CORE_KSTEP_ARRIVALS_H_
#define FOOTHOLD_CORE_KSTEP_ARRIVALS_H_

#include <cstdint>
#include <utility>
#include <vector>

#include "core/kstep/trajectory_set.h"
#include "core/kstep/worker_team.h"

namespace foothold::kstep {

// Arrivals at every point sorted by window, with a skip list over the unassigned ones.
class Arrivals {
 public:
  // `links` from MakeTrajectorySet (their arrays become the arrivals').
  Arrivals(const BounceLimits& bounce, const TrajectorySet& set, TrajectoryLinks links,
           WorkerTeam& team);

  // Positions [begin, end) of the arrivals at `point`.
  int32_t begin(int point) const { return begin_[point]; }
  int32_t end(int point) const { return begin_[point + 1]; }
  // Where arrival x (a trajectory from another point to this one) sits in set.by_angle, and
  // the point it comes from.
  int32_t position(int32_t x) const { return position_[x]; }
  int32_t from(int32_t x) const { return from_[x]; }
  // The window of arrival x at `point`: ReachWindow's, computed the same way.
  double lo(int point, int32_t x) const { return reflected_[x] - theta_[point]; }
  double hi(int point, int32_t x) const { return reflected_[x] + theta_[point]; }

  void MarkAssigned(int32_t x) { next_unassigned_[x] = x + 1; }

  // The array of window centres (one double per trajectory), for reuse once the sweep is over.
  Array<double> TakeWindowCentres() && { return std::move(reflected_); }

  // The first position in [from, end(point)) whose window reaches `angle` (hi >= angle), or
  // end(point): galloping, O(log distance).
  int32_t FirstReaching(int point, int32_t from, double angle) const;

  // Smallest unassigned position in [x, end), or `end`, where end is the end of x's point:
  // the walk never reads past it, so points can be swept concurrently. Path halving keeps
  // repeated skips cheap.
  int32_t NextUnassigned(int32_t x, int32_t end) {
    while (x < end && next_unassigned_[x] != x) {
      const int32_t next = next_unassigned_[x];
      if (next < end) next_unassigned_[x] = next_unassigned_[next];
      x = next_unassigned_[x];
    }
    return x;
  }

 private:
  std::vector<int32_t> begin_;
  std::vector<double> theta_;  // per point
  Array<int32_t> position_;
  Array<int32_t> from_;
  Array<double> reflected_;  // the window's centre (its ends are centre -/+ theta)
  // Values never exceed the end of their point's range (MarkAssigned writes x + 1, halving
  // copies values from within the range).
  Array<int32_t> next_unassigned_;
};

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_ARRIVALS_H_
