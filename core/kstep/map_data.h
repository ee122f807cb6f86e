// Everything a built map holds (internal to core/kstep), and the two build stages shared by
// Map::Build and Map::Deserialize: preparing the points, and finishing from the free pairs.
#ifndef FOOTHOLD_CORE_KSTEP_MAP_DATA_H_
#define FOOTHOLD_CORE_KSTEP_MAP_DATA_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/kstep/array.h"
#include "core/kstep/build_progress.h"
#include "core/kstep/free_pairs.h"
#include "core/kstep/map.h"
#include "core/kstep/successor_index.h"
#include "core/kstep/trajectory_set.h"
#include "core/kstep/worker_team.h"

namespace foothold::kstep::internal {

struct MapData {
  MapData(geometry::Surface surface_in, MapParams params_in)
      : surface(std::move(surface_in)), params(std::move(params_in)) {}
  // SuccessorIndex points into this object: it lives on the heap and never moves.
  MapData(const MapData&) = delete;
  MapData& operator=(const MapData&) = delete;

  geometry::Surface surface;
  MapParams params;
  std::vector<int64_t> loop_counts;  // discretised points per loop (0 for profiles)
  std::vector<geometry::SurfacePoint> points;
  BounceLimits bounce;  // per point
  FreePairs pairs;      // what Serialize stores (N(N-1)/16 bytes)
  TrajectorySet set;
  Array<double> cost_to_go;  // exact; set.trajectories holds it rounded to float
  SuccessorIndex successors;
  int k_max = -1;
  int num_unreachable = 0;
  std::size_t memory_bytes = 0;

  double ThetaOfLoop(int loop) const {
    return params.theta_max_rad ? *params.theta_max_rad : surface.theta_max_rad(loop);
  }
  // The descent step: see Map::BestSuccessor.
  int32_t BestSuccessor(int32_t id) const;
};

// Bytes a map with this many points may need at the peak of its build (upper bound: every
// ordered pair a trajectory).
double EstimatedBuildBytes(int64_t num_points);

// Validates the parameters against the surface, checks the memory bound, discretises.
absl::StatusOr<std::unique_ptr<MapData>> PrepareMapData(const geometry::Surface& surface,
                                                        const MapParams& params,
                                                        std::size_t max_bytes);

// Trajectory set, k-step assignment, successor index, from the free pairs (kept in the map),
// on the team.
absl::Status CompleteMapData(MapData& data, FreePairs pairs, WorkerTeam& team,
                             BuildProgress& progress, double begin, double end);

}  // namespace foothold::kstep::internal

#endif  // FOOTHOLD_CORE_KSTEP_MAP_DATA_H_
