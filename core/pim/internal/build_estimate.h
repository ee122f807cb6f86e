// How big a recovery map can get, and how long it takes, from its build parameters alone and
// before building: what lets a service refuse a too-fine lattice step or a robot too large at
// once, as kstep::Map::Check does for K-step maps. Counting the samples is exact and cheap
// (sampling.h; the builder counts them too), and Alg. 1 keeps at most `per_sample` poses per
// sample, so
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
// them and within 20x), 21x at 0.05 (882 MiB against 42 MB). On ground that is not one
// straight line, where every member of a rigid group leads the lattice in turn (sampling.h),
// most samples hold no feasible pose: the curved 0.3 m map (26 384 vertices, 140 MB) is bounded
// by 4.6-5 GiB, over 30x. So the build itself stops once what it has solved passes the limit
// (RecoveryBuildOptions::max_bytes), and the map is checked against it once it is done.
//
// Time grows with the joint count much faster than memory: per sample SelectOptimal solves
// the IK from every seed with every set of up to max_straight joints straightened, each solve
// costing in proportion to the dofs and the targets. So
//
//   work = sum over samples of seeds x (1 + sets of <= max_straight joints) x dofs x (1 + k)
//
// (k: the sample's contacts), and seconds = work x kSecondsPerWorkUnit, measured on the
// reference 2-core Xeon VM (shared with other builds) with the default two build threads:
// skeleton5 at step 0.3 0.8 us a unit, planar chains with 3 contacts at step 0.3 1.6 us
// (8 joints, 0.29 s), 1.1 us (16 joints, 2.8 s) and 1.2 us (32 joints, 93 s). 2 us a unit is
// above all of them.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_BUILD_ESTIMATE_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_BUILD_ESTIMATE_H_

#include <chrono>
#include <cstddef>

#include "absl/status/status.h"
#include "core/common/termination.h"
#include "core/geometry/surface.h"
#include "core/pim/internal/builder.h"
#include "core/robot/model.h"

namespace foothold::pim {

inline constexpr std::size_t kEdgesPerVertex = 8;
inline constexpr std::size_t kPathPosesPerEdge = 16;
inline constexpr double kSecondsPerWorkUnit = 2e-6;
// The longest CheckBuildSize counts samples before it gives up (it runs inside an RPC).
inline constexpr std::chrono::milliseconds kMaxEstimateTime{2000};

struct BuildEstimate {
  std::size_t states = 0;    // contact states with at least one sample
  std::size_t samples = 0;   // exact (when complete)
  std::size_t vertices = 0;  // samples x per_sample: bounds the lattice vertices
  std::size_t edges = 0;     // estimated, see above
  std::size_t bytes = 0;     // in memory, estimated
  double work = 0.0;         // see above
  double seconds = 0.0;      // work x kSecondsPerWorkUnit
  // False when counting stopped early: over a limit of EstimateStop (the figures are then
  // already above it) or out of time (they are what was counted so far).
  bool complete = true;
  bool timed_out = false;
  std::size_t states_counted = 0;
};

// When EstimateBuild may stop counting: as soon as the estimate is over a limit (0: none), or
// when `stop` says so (a deadline: the figures are then what was counted, timed_out is set).
struct EstimateStop {
  std::size_t max_bytes = 0;
  double max_seconds = 0.0;
  Termination stop;
};

BuildEstimate EstimateBuild(const robot::RobotModel& model, const geometry::Surface& surface,
                            const RecoveryBuildParams& params, const EstimateStop& stop = {});

// RESOURCE_EXHAUSTED with the estimate when it is over `max_bytes` or `max_seconds` (0: no
// limit), or when its samples cannot be counted within kMaxEstimateTime.
absl::Status CheckBuildSize(const robot::RobotModel& model, const geometry::Surface& surface,
                            const RecoveryBuildParams& params, std::size_t max_bytes,
                            double max_seconds = 0.0);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_BUILD_ESTIMATE_H_
