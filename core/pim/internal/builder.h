// Building a recovery map (its graph: roadmap.h) of a robot on a ground profile (thesis chapter 3,
// specialised for recovery in chapter 4):
//
//  1. Per contact state (in parallel): sample it (sampling.h) and solve its pseudo-inverse
//     (pseudo_inverse.h, Alg. 1 lines 1-9).
//  2. Per contact state (in parallel): edges between lattice neighbours with Reachable in both
//     directions (Alg. 1 lines 10-14, Alg. 2): the moving contact slides, the others stick. On a
//     straight profile also the anchor's own slides (the other contacts shift on the lattice).
//  3. Connectivity between adjacent states (thesis 3.5), quasi-statically: a pose of state C + c
//     that is also feasible with c unloaded is copied into state C (a "transition" vertex; the
//     make/break edge between the two is the load moving on or off c, which is feasible
//     throughout because the equilibria of one pose form a convex set). Each transition vertex
//     is then joined to the vertices of C that hold the same contacts (a posture change at fixed
//     contacts, Reachable with w = w') or the same but one, at most one lattice step away (a
//     slide), keeping the `transition_links` nearest in configuration (partners.h).
//
// Built with the build limits (the robot's unless given); every vertex and edge records its
// TorqueNeed so queries mask instead of rebuilding. Same inputs and seed, same bytes.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_BUILDER_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_BUILDER_H_

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/common/termination.h"
#include "core/geometry/surface.h"
#include "core/pim/internal/pseudo_inverse.h"
#include "core/pim/internal/reachable.h"
#include "core/pim/internal/roadmap.h"
#include "core/pim/internal/sampling.h"
#include "core/pim/recovery_map.h"
#include "core/robot/model.h"
#include "core/statics/margin.h"

namespace foothold::pim {

struct RecoveryBuildParams {
  SamplingParams sampling;
  ReachParams reach;
  SelectParams select;
  Eigen::VectorXd build_limits;  // per joint, Nm; empty: the robot's torque limits
  // Every vertex and edge holds this stability margin (m, in [0, statics::kMaxMargin]) under
  // the build limits, and records what holding it needs (core/statics/margin.h).
  double stability_margin = statics::kDefaultMargin;
  std::uint64_t seed = 1;
  int transition_links = 4;  // partners per transition vertex, either kind (partners.h)
  // Poses the map must hold (for example the standing poses of standing.h): each becomes a
  // vertex of the contact state it touches (canonical frame on a straight profile) and is
  // joined to that state like a transition vertex. Infeasible ones are skipped.
  std::vector<Eigen::VectorXd> extra_poses;
  int threads = 0;  // 0: every hardware thread
};

absl::StatusOr<Roadmap> BuildRoadmap(const robot::RobotModel& model,
                                     const geometry::Surface& surface,
                                     const RecoveryBuildParams& params,
                                     const RecoveryBuildOptions& options = {});

// Sharded builds: shard `shard` (0-based) of `num_shards` solves the contact states dealt to
// it (longest first to the least loaded shard, by sample count: deterministic) through steps
// 1, 2 and the first half of 3, and returns them as opaque bytes; MergeShards takes every
// shard's bytes (any order, each state exactly once), finishes step 3 and returns the map
// BuildRoadmap would, byte for byte. The same model, surface and params go to every call; the
// caller checks that the parts belong to one build (the bytes say only which states they hold).
absl::StatusOr<std::string> BuildShard(const robot::RobotModel& model,
                                       const geometry::Surface& surface,
                                       const RecoveryBuildParams& params, int shard, int num_shards,
                                       const RecoveryBuildOptions& options = {});
absl::StatusOr<Roadmap> MergeShards(const robot::RobotModel& model,
                                    const geometry::Surface& surface,
                                    const RecoveryBuildParams& params,
                                    const std::vector<std::string>& parts,
                                    const RecoveryBuildOptions& options = {});

// A pose moved along a straight profile by arc length `shift` (the profile's direction).
Eigen::VectorXd TranslateAlong(const geometry::Surface& surface, const Eigen::VectorXd& q,
                               double shift);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_BUILDER_H_
