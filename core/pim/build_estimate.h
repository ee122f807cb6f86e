// How big a recovery map can get, from its build parameters alone and before building: what
// lets a service refuse a too-fine lattice step at once, as kstep::Map::Check does for K-step
// maps. Counting the samples is exact and cheap (sampling.h, milliseconds; the builder counts
// them too), and Alg. 1 keeps at most `per_sample` poses per sample, so
//
//   lattice vertices <= samples x per_sample                                   (a bound)
//
// The rest cannot be bounded usefully without building: which poses survive, how many are
// copied across transitions, and how long each edge's bisected path is. Structural bounds
// for those are 60x the real maps, which would refuse maps that fit. So the estimate is
//
//   vertices = samples x per_sample, edges = kEdgesPerVertex per vertex, each edge with
//   kPathPosesPerEdge intermediate poses, at the sizes Roadmap::memory_bytes counts,
//
// with allowances above the maps we have built (flat ground, steps 0.05-0.4 m: every vertex,
// transitions included, within samples x per_sample; 4.4-6.1 edges per vertex; the curved
// 0.3 m map has 4.4). Conservative: 8x the real memory at steps 0.3-0.4 (a test holds it above
// them and within 20x), 21x at 0.05 (882 MiB against 42 MB). The build is still checked
// against the limit once it is done.
#ifndef FOOTHOLD_CORE_PIM_BUILD_ESTIMATE_H_
#define FOOTHOLD_CORE_PIM_BUILD_ESTIMATE_H_

#include <cstddef>

#include "absl/status/status.h"
#include "core/geometry/surface.h"
#include "core/pim/builder.h"
#include "core/robot/model.h"

namespace foothold::pim {

inline constexpr std::size_t kEdgesPerVertex = 8;
inline constexpr std::size_t kPathPosesPerEdge = 16;

struct BuildEstimate {
  std::size_t states = 0;    // contact states with at least one sample
  std::size_t samples = 0;   // exact
  std::size_t vertices = 0;  // samples x per_sample: bounds the lattice vertices
  std::size_t edges = 0;     // estimated, see above
  std::size_t bytes = 0;     // in memory, estimated
};

BuildEstimate EstimateBuild(const robot::RobotModel& model, const geometry::Surface& surface,
                            const RecoveryBuildParams& params);

// RESOURCE_EXHAUSTED with the estimate when it is over `max_bytes` (0: no limit).
absl::Status CheckBuildSize(const robot::RobotModel& model, const geometry::Surface& surface,
                            const RecoveryBuildParams& params, std::size_t max_bytes);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_BUILD_ESTIMATE_H_
