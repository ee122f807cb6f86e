// Everything a built gravity map holds (internal to core/kstep_gravity), and the build stages
// shared by Map::Build and Map::Deserialize.
#ifndef FOOTHOLD_CORE_KSTEP_GRAVITY_MAP_DATA_H_
#define FOOTHOLD_CORE_KSTEP_GRAVITY_MAP_DATA_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry/surface.h"
#include "core/kstep/angles.h"
#include "core/kstep_gravity/departure_index.h"
#include "core/kstep_gravity/map.h"

namespace foothold::kstep_gravity::internal {

struct MapData {
  MapData(geometry::Surface surface_in, MapParams params_in)
      : surface(std::move(surface_in)), params(std::move(params_in)) {}

  geometry::Surface surface;
  MapParams params;
  std::vector<int64_t> loop_counts;
  std::vector<geometry::SurfacePoint> points;
  std::vector<double> mirror;  // per point: kstep::MirrorAngle of its normal
  std::vector<double> theta;   // per point: deviation limit
  std::vector<double> speeds;  // per bin
  int branches = 1;            // launches per (pair, speed) kept apart: 1 with g = 0, else 2
  // One bit per candidate (from, bin, to, branch) in that order: the flight is free.
  std::vector<uint64_t> valid;
  std::vector<Trajectory> trajectories;
  std::vector<double> launch_angle;   // per trajectory
  std::vector<double> arrival_angle;  // per trajectory: of the arrival velocity
  std::vector<double> arrival_speed;  // per trajectory (energy conservation)
  DepartureIndex departures;          // groups point * bins + bin
  int k_max = -1;
  int num_unreachable = 0;
  std::size_t memory_bytes = 0;

  bool zero_gravity() const { return params.gravity.x() == 0.0 && params.gravity.y() == 0.0; }
  int num_bins() const { return params.speed_bins; }
  int64_t CandidateIndex(int from, int bin, int to, int branch) const {
    const int64_t n = static_cast<int64_t>(points.size());
    return ((from * int64_t{num_bins()} + bin) * n + to) * branches + branch;
  }
  int64_t num_candidates() const {
    const int64_t n = static_cast<int64_t>(points.size());
    return n * n * num_bins() * branches;
  }
  double ThetaOfLoop(int loop) const {
    return params.theta_max_rad ? *params.theta_max_rad : surface.theta_max_rad(loop);
  }
  // Bins b with |speeds[b] - speed| <= dv_max: [first, last).
  std::pair<int, int> BinsWithin(double speed) const;
  // The outgoing angles allowed after arriving along `angle` at `point`.
  kstep::AngleWindow Window(int point, double angle) const {
    return kstep::ReachWindow(angle, mirror[point], theta[point]);
  }
  // Best labelled departure from `point` allowed after arriving with this angle and speed
  // (in `index`, by default the map's).
  Label BestDeparture(int point, double angle, double speed) const {
    return BestDeparture(departures, point, angle, speed);
  }
  Label BestDeparture(const DepartureIndex& index, int point, double angle, double speed) const;
  bool Reachable(int32_t id, int32_t next) const;
  int32_t BestSuccessor(int32_t id) const;
};

// Reports the fraction done and answers the build's termination status (BuildOptions::stop).
using StopCheck = std::function<absl::Status(double fraction)>;

// Validates the parameters (naming the field), the goal and the memory bound; discretises.
absl::StatusOr<std::unique_ptr<MapData>> PrepareMapData(const geometry::Surface& surface,
                                                        const MapParams& params,
                                                        std::size_t max_bytes);

// Finds which candidates fly free (data.valid), reporting fractions in [0, 0.8].
absl::Status FindFreeFlights(MapData& data, const StopCheck& check);

// Trajectories, angles and speeds from data.valid; DataLoss if a bit names no launch.
absl::Status MakeTrajectories(MapData& data);

// Layered k-step assignment with cost-to-go (contacts, then flight time), then the index.
absl::Status AssignKSteps(MapData& data, const StopCheck& check);

}  // namespace foothold::kstep_gravity::internal

#endif  // FOOTHOLD_CORE_KSTEP_GRAVITY_MAP_DATA_H_
