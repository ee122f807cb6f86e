// Sorting lists that are already made of a few sorted stretches (natural merge sort).
//
// The angles of a point's departures, taken in the order of their far ends along the
// surface, and the windows of its arrivals, taken in reverse angle order, rise in a few long
// runs (one per loop, split where the angle wraps). Merging the runs costs O(n log runs)
// instead of O(n log n). Any input is sorted correctly; for a strict total order the result
// is the one std::sort gives.
#ifndef FOOTHOLD_CORE_KSTEP_RUN_SORT_H_
#define FOOTHOLD_CORE_KSTEP_RUN_SORT_H_

#include <algorithm>
#include <cstddef>
#include <vector>

namespace foothold::kstep {

// Sorts `values` by `less` (a strict weak order); `scratch` is reused between calls.
template <typename T, typename Less>
void SortRuns(std::vector<T>& values, std::vector<T>& scratch, std::vector<std::size_t>& bounds,
              Less less) {
  const std::size_t n = values.size();
  // Maximal non-descending runs, strictly descending ones reversed in place.
  bounds.assign(1, 0);
  for (std::size_t begin = 0; begin < n;) {
    std::size_t end = begin + 1;
    if (end < n && less(values[end], values[begin])) {
      while (end < n && less(values[end], values[end - 1])) ++end;
      std::reverse(values.begin() + begin, values.begin() + end);
    } else {
      while (end < n && !less(values[end], values[end - 1])) ++end;
    }
    bounds.push_back(end);
    begin = end;
  }
  // Merge neighbouring runs pairwise until one is left.
  scratch.resize(n);
  while (bounds.size() > 2) {
    std::size_t kept = 1;
    for (std::size_t r = 0; r + 1 < bounds.size(); r += 2) {
      const std::size_t lo = bounds[r], mid = bounds[r + 1];
      const std::size_t hi = r + 2 < bounds.size() ? bounds[r + 2] : mid;
      std::merge(values.begin() + lo, values.begin() + mid, values.begin() + mid,
                 values.begin() + hi, scratch.begin() + lo, less);
      bounds[kept++] = hi;
    }
    bounds.resize(kept);
    values.swap(scratch);
  }
}

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_RUN_SORT_H_
