// Per (point, speed bin): the departures in launch-angle order, with a segment tree of their
// labels, so the best (k, cost, id) departure within an angle window is O(log n).
#ifndef FOOTHOLD_CORE_KSTEP_GRAVITY_DEPARTURE_INDEX_H_
#define FOOTHOLD_CORE_KSTEP_GRAVITY_DEPARTURE_INDEX_H_

#include <cstdint>
#include <limits>
#include <tuple>
#include <vector>

#include "core/kstep/angles.h"

namespace foothold::kstep_gravity::internal {

// A trajectory's label; unassigned ones compare greater than every assigned one.
struct Label {
  int32_t k = std::numeric_limits<int32_t>::max();
  int32_t id = -1;
  double cost = 0.0;
  bool assigned() const { return id >= 0; }
  bool operator<(const Label& o) const {
    return std::tie(k, cost, id) < std::tie(o.k, o.cost, o.id);
  }
};

class DepartureIndex {
 public:
  DepartureIndex() = default;
  // `group_of[id]` = point * bins + bin of each trajectory, `angle[id]` its launch angle.
  DepartureIndex(int num_groups, const std::vector<int32_t>& group_of,
                 const std::vector<double>& angle);

  // Sets the label of trajectory `label.id`; Reset(id) takes it out again.
  void Assign(const Label& label);
  void Reset(int32_t id);
  // The least label among the group's departures with launch angle in the window (tested as
  // kstep::InWindow does); unassigned Label{} if there is none.
  Label Best(int group, const kstep::AngleWindow& window) const;
  // The least label of the group in any direction.
  Label BestAnyDirection(int group) const;
  std::size_t memory_bytes() const;

 private:
  Label RangeMin(int group, int first, int last) const;  // positions [first, last)
  void Set(int32_t position, const Label& label);

  std::vector<int32_t> begin_;     // per group, into the arrays below (size groups + 1)
  std::vector<double> angle_;      // by position: sorted within each group
  std::vector<int32_t> position_;  // per trajectory id: its position
  std::vector<Label> tree_;        // per group: 2 * size nodes starting at 2 * begin
};

}  // namespace foothold::kstep_gravity::internal

#endif  // FOOTHOLD_CORE_KSTEP_GRAVITY_DEPARTURE_INDEX_H_
