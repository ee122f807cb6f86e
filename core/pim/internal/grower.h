// Growing a recovery map where a query failed (thesis 6.1, first paragraph: "incremental"
// maps). A start that cannot be steered onto the map, or whose way onto it leads nowhere, lies
// where the build's samples did not reach: the lattice samples nearest to it are solved again
// by Alg. 1's continuation, seeded from the start itself (the build seeded them from their
// neighbours, which may lie on another branch or none), and joined to the map with the build's
// own checks:
//
//  1. The start (in the map's frame) becomes a vertex of its state, like a pose the build
//     must hold (builder.h, extra poses).
//  2. The `max_samples` samples of that state nearest to it, in order of distance, are solved
//     from the start or from a neighbour solved before them; a pose distinct from the vertices
//     already at its sample becomes a vertex.
//  3. Each new vertex, where it stays feasible with a contact unloaded, is copied into the
//     smaller state (a break/make pair: builder.h, step 3).
//  4. With `rings` 2, the states next to the start's are grown too, since the samples that
//     missed the start's state missed them as well: each state one contact smaller is solved
//     around the start's copy there as in 2, its new poses copied as in 3; each state one
//     contact larger that the map holds is solved around the start with that contact put
//     down, and its poses there, new or the map's, are copied into the start's state (the make
//     that leaves it).
//  5. Each new vertex is joined to the vertices of its state at the same contacts (a posture
//     change) or with one contact moved at most a lattice step (a slide), the `links` nearest
//     in configuration (partners.h), every motion Reachable (Alg. 2) both ways under the build
//     limits with the map's margin.
//  6. New vertices with no way onto the old map are dropped: the planner steers a start onto
//     the nearest vertex it reaches and searches from there, so a dead end would hide the way
//     the rest of the growth opened.
//
// The grown map is a new Roadmap: the old vertices and edges, unchanged and in order, then
// the new ones. Deterministic: the same map and start give the same bytes.
#ifndef FOOTHOLD_CORE_PIM_INTERNAL_GROWER_H_
#define FOOTHOLD_CORE_PIM_INTERNAL_GROWER_H_

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/common/termination.h"
#include "core/geometry/surface.h"
#include "core/pim/contact_state.h"
#include "core/pim/internal/roadmap.h"
#include "core/robot/model.h"

namespace foothold::pim {

struct GrowParams {
  int max_samples = 24;  // lattice samples solved around the start, per grown state
  int links = 6;         // partners each new vertex is joined to, nearest first
  int rings = 2;         // 1: the start's state; 2: also the states next to it (step 4)
};

struct Growth {
  Roadmap map;
  ContactState state = 0;  // where it grew
  int vertices_added = 0;
  int edges_added = 0;
};

// Grows `map` (built for `model` on `surface`) around `start`, a pose resting in `state`
// (settled: settle.h). Preconditions: `start` is feasible in `state` under the map's build
// limits and margin (FailedPrecondition otherwise, with the reason). `stop` is polled between
// samples and motions: its status once it says stop. A growth that adds nothing is not an
// error (vertices_added == 0: the start could not be joined to anything).
absl::StatusOr<Growth> GrowAround(const Roadmap& map, const robot::RobotModel& model,
                                  const geometry::Surface& surface, const Eigen::VectorXd& start,
                                  ContactState state, const GrowParams& params,
                                  const Termination& stop);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_INTERNAL_GROWER_H_
