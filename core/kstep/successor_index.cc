#include "core/kstep/successor_index.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace foothold::kstep {

// A tree node's (k, cost, id) next to it while building, so that comparing two children
// reads neither the trajectories nor the costs. Unreachable: k = INT32_MAX, id -1 (loses to
// any reachable one, as in Better).
struct SuccessorIndex::NodeKey {
  int32_t k;
  int32_t id;
  double cost;
  bool operator<(const NodeKey& o) const {
    if (k != o.k) return k < o.k;
    if (cost != o.cost) return cost < o.cost;
    return id < o.id;
  }
};

SuccessorIndex::SuccessorIndex(const TrajectorySet& set, std::span<const double> cost_to_go,
                               WorkerTeam* team)
    : set_(&set), cost_(cost_to_go), tree_(2 * set.trajectories.size()) {
  const int n = set.num_points();
  if (team == nullptr) {
    std::vector<NodeKey> keys;
    for (int point = 0; point < n; ++point) BuildTree(point, keys);
    return;
  }
  constexpr int kPointsPerChunk = 8;
  team->Run(NumPointChunks(n, kPointsPerChunk), [&](int64_t chunk, int) {
    const PointRange range = PointChunk(chunk, n, kPointsPerChunk);
    std::vector<NodeKey> keys;
    for (int point = range.first; point < range.last; ++point) BuildTree(point, keys);
  });
}

void SuccessorIndex::BuildTree(int point, std::vector<NodeKey>& keys) {
  const TrajectorySet& set = *set_;
  const int32_t base = set.out_begin[point];
  const int32_t m = set.out_begin[point + 1] - base;
  int32_t* tree = tree_.data() + 2 * base;
  if (m > 0) tree[0] = -1;  // unused
  keys.resize(2 * static_cast<size_t>(m));
  for (int32_t x = 0; x < m; ++x) {
    const int32_t id = set.by_angle[base + x];
    const bool reachable = set.trajectories[id].k != kUnreachable;
    tree[m + x] = reachable ? id : -1;
    keys[m + x] = reachable ? NodeKey{set.trajectories[id].k, id, cost_[id]}
                            : NodeKey{std::numeric_limits<int32_t>::max(), -1, 0.0};
  }
  // Better's order, on the copies: the same winner at every node.
  for (int32_t node = m - 1; node >= 1; --node) {
    const NodeKey& left = keys[2 * node];
    const NodeKey& right = keys[2 * node + 1];
    keys[node] = right < left ? right : left;
    tree[node] = keys[node].id;
  }
}

int32_t SuccessorIndex::Better(int32_t a, int32_t b) const {
  if (a < 0) return b;
  if (b < 0) return a;
  const int32_t ka = set_->trajectories[a].k;
  const int32_t kb = set_->trajectories[b].k;
  if (ka != kb) return ka < kb ? a : b;
  const double ca = cost_[a];
  const double cb = cost_[b];
  if (ca != cb) return ca < cb ? a : b;
  return a < b ? a : b;
}

int32_t SuccessorIndex::BestInRange(int point, int32_t first, int32_t last) const {
  const int32_t base = set_->out_begin[point];
  const int32_t m = set_->out_begin[point + 1] - base;
  const int32_t* tree = tree_.data() + 2 * base;
  int32_t best = -1;
  for (first += m, last += m; first < last; first >>= 1, last >>= 1) {
    if (first & 1) best = Better(best, tree[first++]);
    if (last & 1) best = Better(best, tree[--last]);
  }
  return best;
}

int32_t SuccessorIndex::BestAnyDirection(int point) const {
  const int32_t base = set_->out_begin[point];
  const int32_t m = set_->out_begin[point + 1] - base;
  return m == 0 ? -1 : tree_[2 * base + 1];  // the root (a lone leaf is its own root)
}

int32_t SuccessorIndex::Best(int point, const AngleWindow& window) const {
  const int32_t base = set_->out_begin[point];
  const int32_t m = set_->out_begin[point + 1] - base;
  if (m == 0) return -1;
  const double* angles = set_->by_angle_value.data() + base;
  int32_t best = -1;
  // The window may stick out of [-pi, pi]: look at each unrolled copy of the departures.
  for (int copy = 0; copy < 3; ++copy) {
    if (UnrolledAngle(angles[m - 1], copy) < window.lo ||
        UnrolledAngle(angles[0], copy) > window.hi) {
      continue;
    }
    const int32_t first = static_cast<int32_t>(
        std::partition_point(angles, angles + m,
                             [&](double a) { return UnrolledAngle(a, copy) < window.lo; }) -
        angles);
    const int32_t last = static_cast<int32_t>(
        std::partition_point(angles + first, angles + m,
                             [&](double a) { return UnrolledAngle(a, copy) <= window.hi; }) -
        angles);
    if (first < last) best = Better(best, BestInRange(point, first, last));
  }
  return best;
}

}  // namespace foothold::kstep
