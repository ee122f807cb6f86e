#include "core/kstep_gravity/departure_index.h"

#include <algorithm>
#include <numeric>

namespace foothold::kstep_gravity::internal {

DepartureIndex::DepartureIndex(int num_groups, const std::vector<int32_t>& group_of,
                               const std::vector<double>& angle) {
  const int32_t n = static_cast<int32_t>(group_of.size());
  begin_.assign(static_cast<size_t>(num_groups) + 1, 0);
  for (int32_t g : group_of) ++begin_[static_cast<size_t>(g) + 1];
  std::partial_sum(begin_.begin(), begin_.end(), begin_.begin());
  std::vector<int32_t> order(static_cast<size_t>(n));
  std::vector<int32_t> fill(begin_.begin(), begin_.end() - 1);
  for (int32_t id = 0; id < n; ++id) order[static_cast<size_t>(fill[group_of[id]]++)] = id;
  for (int g = 0; g < num_groups; ++g) {
    std::sort(order.begin() + begin_[g], order.begin() + begin_[g + 1],
              [&](int32_t a, int32_t b) { return std::tie(angle[a], a) < std::tie(angle[b], b); });
  }
  angle_.resize(static_cast<size_t>(n));
  position_.resize(static_cast<size_t>(n));
  for (int32_t p = 0; p < n; ++p) {
    angle_[static_cast<size_t>(p)] = angle[order[static_cast<size_t>(p)]];
    position_[order[static_cast<size_t>(p)]] = p;
  }
  tree_.assign(2 * static_cast<size_t>(n), Label{});
}

void DepartureIndex::Assign(const Label& label) { Set(position_[label.id], label); }

void DepartureIndex::Reset(int32_t id) { Set(position_[id], Label{}); }

void DepartureIndex::Set(int32_t p, const Label& label) {
  int32_t g =
      static_cast<int32_t>(std::upper_bound(begin_.begin(), begin_.end(), p) - begin_.begin()) - 1;
  // Within the group's tree (leaves at size + offset), bottom-up.
  const int32_t base = 2 * begin_[g], size = begin_[g + 1] - begin_[g];
  int32_t node = size + (p - begin_[g]);
  tree_[base + node] = label;
  for (node /= 2; node >= 1; node /= 2) {
    tree_[base + node] = std::min(tree_[base + 2 * node], tree_[base + 2 * node + 1]);
  }
}

Label DepartureIndex::RangeMin(int group, int first, int last) const {
  const int32_t base = 2 * begin_[group], size = begin_[group + 1] - begin_[group];
  Label best;
  for (int32_t lo = first + size, hi = last + size; lo < hi; lo /= 2, hi /= 2) {
    if (lo & 1) best = std::min(best, tree_[base + lo++]);
    if (hi & 1) best = std::min(best, tree_[base + --hi]);
  }
  return best;
}

Label DepartureIndex::Best(int group, const kstep::AngleWindow& window) const {
  // Nothing labelled in the group (the root of its tree): no search.
  if (!BestAnyDirection(group).assigned()) return Label{};
  const auto first = angle_.begin() + begin_[group], last = angle_.begin() + begin_[group + 1];
  Label best;
  for (int copy = 0; copy < 3; ++copy) {
    // Angles a with window.Contains(UnrolledAngle(a, copy)).
    const double shift = (copy - 1) * kstep::kTwoPi;
    if (window.hi - shift < -kstep::kPi || window.lo - shift > kstep::kPi) continue;
    auto lo =
        std::lower_bound(first, last, window.lo, [&](double a, double v) { return a + shift < v; });
    auto hi =
        std::upper_bound(lo, last, window.hi, [&](double v, double a) { return v < a + shift; });
    if (lo < hi) {
      best = std::min(best,
                      RangeMin(group, static_cast<int>(lo - first), static_cast<int>(hi - first)));
    }
  }
  return best;
}

Label DepartureIndex::BestAnyDirection(int group) const {
  // Every node of the bottom-up tree descends from node 1 (the leaf itself for one departure).
  if (begin_[group + 1] == begin_[group]) return Label{};
  return tree_[2 * static_cast<size_t>(begin_[group]) + 1];
}

std::size_t DepartureIndex::memory_bytes() const {
  return begin_.size() * sizeof(int32_t) + angle_.size() * sizeof(double) +
         position_.size() * sizeof(int32_t) + tree_.size() * sizeof(Label);
}

}  // namespace foothold::kstep_gravity::internal
