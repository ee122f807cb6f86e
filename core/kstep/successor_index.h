// Best reachable departure from a point within an angular window, in O(log N).
//
// "Best" is the lexicographic minimum of (k, cost-to-go, id) over trajectories that reach
// the goal; the id makes it a total order, so the answer never depends on evaluation order.
// One bottom-up segment tree per point over its departures in angle order (TrajectorySet's
// by_angle), 2 ints per trajectory.
#ifndef FOOTHOLD_CORE_KSTEP_SUCCESSOR_INDEX_H_
#define FOOTHOLD_CORE_KSTEP_SUCCESSOR_INDEX_H_

#include <cstdint>
#include <span>
#include <vector>

#include "core/kstep/angles.h"
#include "core/kstep/array.h"
#include "core/kstep/trajectory_set.h"
#include "core/kstep/worker_team.h"

namespace foothold::kstep {

class SuccessorIndex {
 public:
  SuccessorIndex() = default;
  // `set` (with k assigned) and `cost_to_go` must outlive the index. Built point by point on
  // `team` when given.
  SuccessorIndex(const TrajectorySet& set, std::span<const double> cost_to_go,
                 WorkerTeam* team = nullptr);

  // Id of the best reachable trajectory leaving `point` with its angle in `window`, or -1.
  int32_t Best(int point, const AngleWindow& window) const;

  // Id of the best reachable trajectory leaving `point` in any direction, or -1: a lower
  // bound on what any window at the point can give.
  int32_t BestAnyDirection(int point) const;

  std::size_t memory_bytes() const { return HeldBytes(tree_); }

 private:
  int32_t Better(int32_t a, int32_t b) const;
  struct NodeKey;  // successor_index.cc
  void BuildTree(int point, std::vector<NodeKey>& keys);
  // Best over by_angle positions [first, last) of `point` (local positions).
  int32_t BestInRange(int point, int32_t first, int32_t last) const;

  const TrajectorySet* set_ = nullptr;
  std::span<const double> cost_;
  Array<int32_t> tree_;  // point i's tree at [2 out_begin[i], 2 out_begin[i+1])
};

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_SUCCESSOR_INDEX_H_
