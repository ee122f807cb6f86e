// Backward assignment of k-step numbers and cost-to-go (thesis Alg. 3 and section 5.6).
//
// Layer 0 is every trajectory whose segment meets the goal disc. Layer k+1 is every still
// unassigned trajectory r_pi with a reachable successor r_ij in layer k; its cost-to-go is
// |r_pi| + min of those successors' cost-to-go, so costs are exact lexicographic
// (contacts, then length) optima over the map.
//
// Speed: at a point i the successors of an arrival are the outgoing trajectories whose angle
// lies in its window [reflected - theta, reflected + theta]. Arrivals at i are sorted by
// window (both ends are monotone in the reflected angle), outgoing ones by angle. For a
// layer, each outgoing trajectory of that layer selects a contiguous run of arrivals
// (arrivals.h); unassigned arrivals in the union of runs are visited once through a skip
// list, and their minimum successor cost comes from a sliding-window minimum. Total
// O(|T| log N) instead of the naive O(N^3).
//
// Layer 0 needs the segment's entry into the goal disc; trajectories whose bounding box is
// clearly away from the disc skip that computation (they cannot enter it).
#ifndef FOOTHOLD_CORE_KSTEP_ASSIGNMENT_H_
#define FOOTHOLD_CORE_KSTEP_ASSIGNMENT_H_

#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/kstep/array.h"
#include "core/kstep/build_progress.h"
#include "core/kstep/map.h"
#include "core/kstep/trajectory_set.h"
#include "core/kstep/worker_team.h"

namespace foothold::kstep {

struct AssignmentResult {
  Array<double> cost_to_go;  // per trajectory; meaningful where k != kUnreachable
  int k_max = -1;            // -1 when no trajectory reaches the goal
  int num_unreachable = 0;
};

// Fills set.trajectories[*].k and .cost_to_go (as float) and returns the exact costs.
// `links` are MakeTrajectorySet's (consumed). Each layer runs on the team point by point: a point's
// arrivals are assigned only from the departures at that point, so the result is the same
// for any team size.
absl::StatusOr<AssignmentResult> AssignKSteps(const std::vector<geometry::SurfacePoint>& points,
                                              const BounceLimits& bounce, const Goal& goal,
                                              TrajectorySet& set, TrajectoryLinks links,
                                              WorkerTeam& team, BuildProgress& progress,
                                              double begin, double end);

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_ASSIGNMENT_H_
