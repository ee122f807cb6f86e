// The trajectory set T (thesis 5.3.1) in the layout the map works on.
//
// Trajectories are numbered in (from, to) order, so the ones leaving point i are the id range
// [out_begin[i], out_begin[i+1]). For the angular queries the same range of `by_angle` lists
// those ids again sorted by (outgoing angle, id), with their angles in `by_angle_value`.
#ifndef FOOTHOLD_CORE_KSTEP_TRAJECTORY_SET_H_
#define FOOTHOLD_CORE_KSTEP_TRAJECTORY_SET_H_

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/geometry/surface.h"
#include "core/kstep/angles.h"
#include "core/kstep/array.h"
#include "core/kstep/free_pairs.h"
#include "core/kstep/map.h"
#include "core/kstep/worker_team.h"

namespace foothold::kstep {

struct TrajectorySet {
  Array<Trajectory> trajectories;  // k and cost_to_go are filled by the assignment
  std::vector<int32_t> out_begin;  // size N + 1
  Array<int32_t> by_angle;         // trajectory ids, per point sorted by angle
  Array<double> by_angle_value;    // DirectionAngle(to - from) of by_angle[x]

  int num_points() const { return static_cast<int>(out_begin.size()) - 1; }
  int32_t size() const { return static_cast<int32_t>(trajectories.size()); }
  std::size_t memory_bytes() const;
};

// What a bounce at each discretised point can do.
struct BounceLimits {
  std::vector<double> mirror;  // MirrorAngle of the point's normal
  std::vector<double> theta;   // deviation limit
};

// Window of outgoing angles reachable at t.to after flying along t, whose direction angle is
// `angle` (DirectionAngle(to - from)). The one definition used by the assignment and the
// descent, so both see exactly the same successors.
inline AngleWindow ArrivalWindow(const BounceLimits& bounce, const Trajectory& t, double angle) {
  return ReachWindow(angle, bounce.mirror[t.to], bounce.theta[t.to]);
}

// What the assignment needs about T besides the set; kept only while building.
struct TrajectoryLinks {
  TrajectoryLinks() = default;
  // Links in `scratch`, where the assignment also takes its temporary arrays.
  explicit TrajectoryLinks(ScratchArena* scratch_in)
      : scratch(scratch_in),
        reverse(ScratchArray<int32_t>(scratch_in)),
        arrival_position(ScratchArray<int32_t>(scratch_in)) {}

  // The build's region for temporary arrays (nullptr: each array its own allocation).
  ScratchArena* scratch = nullptr;
  Array<int32_t> reverse;  // per id: the id of the same pair flown the other way
  // Per id r = (j -> i): the by_angle position and angle of reverse[r] = (i -> j), the
  // arrival at j. Indexed so that a point's arrivals lie in its own id range. The angles'
  // array ends up as the map's costs (assignment.h), so it is never in `scratch`.
  Array<int32_t> arrival_position;
  Array<double> arrival_angle;

  // Bytes of scratch for the links and the assignment of `trajectories` trajectories.
  static std::size_t ScratchBytes(int64_t trajectories);
};

// Both directions of every free pair, and their links. Angles are computed and sorted point
// by point on the team.
TrajectorySet MakeTrajectorySet(const std::vector<geometry::SurfacePoint>& points,
                                const FreePairs& pairs, WorkerTeam& team, TrajectoryLinks* links);

// Points [first, last) of chunk `chunk` when a team splits `num_points` into chunks of about
// `per_chunk` points.
struct PointRange {
  int first, last;
};
inline int64_t NumPointChunks(int num_points, int per_chunk) {
  return (num_points + per_chunk - 1) / per_chunk;
}
inline PointRange PointChunk(int64_t chunk, int num_points, int per_chunk) {
  const int first = static_cast<int>(chunk) * per_chunk;
  return {first, std::min(num_points, first + per_chunk)};
}

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_TRAJECTORY_SET_H_
