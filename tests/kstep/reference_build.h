// The k-step build as it was before the parallel, output-sensitive one (kept verbatim), as a
// reference: every pair tested against every loop with Surface::SegmentInFreeSpace, the
// trajectory set, arrivals and layered assignment on one thread. The fast build must give
// exactly the same arrays, bit for bit; bench_kstep times both in the same run.
#ifndef FOOTHOLD_TESTS_KSTEP_REFERENCE_BUILD_H_
#define FOOTHOLD_TESTS_KSTEP_REFERENCE_BUILD_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/kstep/array.h"
#include "core/kstep/free_pairs.h"
#include "core/kstep/map.h"

namespace foothold::kstep::reference {

struct ReferenceMap {
  FreePairs pairs;
  Array<Trajectory> trajectories;  // sorted by (from, to), k and float cost filled
  std::vector<int32_t> out_begin;
  Array<int32_t> by_angle;
  Array<double> by_angle_value;
  std::vector<double> cost_to_go;  // exact
  int k_max = -1;
  int num_unreachable = 0;
  // Map::BestSuccessor for every trajectory (when asked for), from a successor index over
  // these arrays.
  std::vector<int32_t> best_successor;
};

// The whole build (discretisation and validation as Map::Build does them, and the successor
// index); `list_successors` also fills best_successor (not part of a build).
absl::StatusOr<ReferenceMap> BuildReference(const geometry::Surface& surface,
                                            const MapParams& params, bool list_successors);

// Only the free pairs, the old way: every pair through Surface::SegmentInFreeSpace.
FreePairs ReferenceFreePairs(const geometry::Surface& surface,
                             const std::vector<geometry::SurfacePoint>& points);

}  // namespace foothold::kstep::reference

#endif  // FOOTHOLD_TESTS_KSTEP_REFERENCE_BUILD_H_
