#include "core/kstep/map.h"

#include <cmath>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "core/kstep/assignment.h"
#include "core/kstep/discretize.h"
#include "core/kstep/goal_disc.h"
#include "core/kstep/human_bytes.h"
#include "core/kstep/map_data.h"
#include "core/kstep/plan_query.h"

namespace foothold::kstep {
namespace internal {
namespace {

// Bytes per potential trajectory at the peak of a build, an upper bound: the trajectory set
// (16 + 4 + 8), its links (reverse, arrival slots: 16, which become the arrivals, with a
// skip list: 4), costs by position (8) and the layers (about 5) come to about 60; the
// successor index (8) replaces the arrivals. The bound kept from the previous layout leaves
// room for the sort buffers and the allocator (arrays from 512 KiB on are rounded up to
// whole 2 MiB pages: array.h).
constexpr double kBuildBytesPerTrajectory = 104.0;
constexpr double kBytesPerPoint = 128.0;

absl::Status ValidateTheta(const MapParams& params) {
  if (!params.theta_max_rad) return absl::OkStatus();
  const double theta = *params.theta_max_rad;
  if (!std::isfinite(theta) || theta < 0.0 || theta >= kPi / 2) {
    return absl::InvalidArgumentError(
        absl::StrFormat("theta_max_rad must be in [0, pi/2), got %g", theta));
  }
  return absl::OkStatus();
}

}  // namespace

double EstimatedBuildBytes(int64_t num_points) {
  const double n = static_cast<double>(num_points);
  return n * (n - 1.0) * kBuildBytesPerTrajectory + n * n / 16.0 + n * kBytesPerPoint;
}

int32_t MapData::BestSuccessor(int32_t id) const {
  const Trajectory& t = set.trajectories[id];
  if (t.k <= 0) return -1;
  const double angle = DirectionAngle(points[t.to].position - points[t.from].position);
  return successors.Best(t.to, ArrivalWindow(bounce, t, angle));
}

absl::StatusOr<std::unique_ptr<MapData>> PrepareMapData(const geometry::Surface& surface,
                                                        const MapParams& params,
                                                        std::size_t max_bytes) {
  if (absl::Status status = ValidateTheta(params); !status.ok()) return status;
  absl::StatusOr<std::vector<int64_t>> counts = CountPointsPerLoop(surface, params.ds);
  if (!counts.ok()) return counts.status();
  int64_t num_points = 0;
  for (int64_t count : *counts) num_points += count;
  const double needed = EstimatedBuildBytes(num_points);
  if (needed > static_cast<double>(max_bytes)) {
    return absl::ResourceExhaustedError(absl::StrFormat(
        "ds=%g gives N=%d discretised points and up to N(N-1)=%.3g trajectories; building the "
        "map would need about %s, more than max_bytes=%s",
        params.ds, num_points, static_cast<double>(num_points) * (num_points - 1.0),
        HumanBytes(needed), HumanBytes(static_cast<double>(max_bytes))));
  }
  // Trajectory ids are 32-bit.
  if (static_cast<double>(num_points) * (num_points - 1.0) >= 2147483647.0) {
    return absl::ResourceExhaustedError(absl::StrFormat(
        "ds=%g gives N=%d discretised points: up to N(N-1)=%.3g trajectories, more than the "
        "map's 32-bit trajectory ids can number",
        params.ds, num_points, static_cast<double>(num_points) * (num_points - 1.0)));
  }
  if (absl::Status status = ValidateGoal(surface, params.goal); !status.ok()) return status;

  auto data = std::make_unique<MapData>(surface, params);
  data->loop_counts = *std::move(counts);
  data->points = DiscretizeLoops(data->surface, data->loop_counts);
  for (const geometry::SurfacePoint& point : data->points) {
    data->bounce.mirror.push_back(MirrorAngle(point.normal));
    data->bounce.theta.push_back(data->ThetaOfLoop(point.loop));
  }
  return data;
}

absl::Status CompleteMapData(MapData& data, FreePairs pairs, WorkerTeam& team,
                             BuildProgress& progress, double begin, double end) {
  data.pairs = std::move(pairs);
  {
    // The links and the assignment's temporary arrays share one region, gone before the
    // successor index is allocated.
    ScratchArena scratch(TrajectoryLinks::ScratchBytes(2 * data.pairs.num_free_pairs()));
    TrajectoryLinks links(&scratch);
    data.set = MakeTrajectorySet(data.points, data.pairs, team, &links);
    if (absl::Status status = progress.CheckStop(); !status.ok()) return status;
    absl::StatusOr<AssignmentResult> assignment =
        AssignKSteps(data.points, data.bounce, data.params.goal, data.set, std::move(links), team,
                     progress, begin, end);
    if (!assignment.ok()) return assignment.status();
    data.cost_to_go = std::move(assignment->cost_to_go);
    data.k_max = assignment->k_max;
    data.num_unreachable = assignment->num_unreachable;
  }
  data.successors = SuccessorIndex(data.set, data.cost_to_go, &team);
  data.memory_bytes =
      sizeof(MapData) + data.loop_counts.capacity() * sizeof(int64_t) +
      data.points.capacity() * sizeof(geometry::SurfacePoint) +
      (data.bounce.mirror.capacity() + data.bounce.theta.capacity()) * sizeof(double) +
      data.pairs.words().capacity() * sizeof(uint64_t) + data.set.memory_bytes() +
      HeldBytes(data.cost_to_go) + data.successors.memory_bytes();
  return absl::OkStatus();
}

}  // namespace internal

Map::Map(std::shared_ptr<const internal::MapData> data) : data_(std::move(data)) {}

absl::Status Map::Check(const geometry::Surface& surface, const MapParams& params,
                        std::size_t max_bytes) {
  return internal::PrepareMapData(surface, params, max_bytes).status();
}

absl::StatusOr<Map> Map::Build(const geometry::Surface& surface, const MapParams& params,
                               const BuildOptions& options) {
  BuildProgress progress(options);
  absl::StatusOr<std::unique_ptr<internal::MapData>> data =
      internal::PrepareMapData(surface, params, options.max_bytes);
  if (!data.ok()) return data.status();
  if (absl::Status status = progress.CheckStop(); !status.ok()) return status;
  progress.Report(0.0, 1.0, 0.0);
  const int64_t num_points = static_cast<int64_t>((*data)->points.size());
  WorkerTeam team(WorkerTeam::ThreadsFor(options.threads, FreePairs::NumPairs(num_points)));
  // Testing segments and the assignment take about the same time (bench_kstep's profile).
  constexpr double kPairsShare = 0.5;
  absl::StatusOr<FreePairs> pairs =
      FindFreePairs((*data)->surface, (*data)->points, team, progress, 0.0, kPairsShare);
  if (!pairs.ok()) return pairs.status();
  if (absl::Status status =
          internal::CompleteMapData(**data, *std::move(pairs), team, progress, kPairsShare, 1.0);
      !status.ok()) {
    return status;
  }
  progress.Report(0.0, 1.0, 1.0);
  return Map(std::shared_ptr<const internal::MapData>(*std::move(data)));
}

const MapParams& Map::params() const { return data_->params; }
const geometry::Surface& Map::surface() const { return data_->surface; }
const std::vector<geometry::SurfacePoint>& Map::points() const { return data_->points; }
std::span<const Trajectory> Map::trajectories() const { return data_->set.trajectories; }
int Map::num_unreachable() const { return data_->num_unreachable; }
int Map::k_max() const { return data_->k_max; }
std::size_t Map::memory_bytes() const { return data_->memory_bytes; }
double Map::theta_at(int point) const { return data_->bounce.theta[point]; }

absl::StatusOr<Plan> Map::PlanFrom(const Vec2& start, const Vec2& direction) const {
  return internal::PlanFromMap(*data_, start, direction);
}

int Map::BestSuccessor(int id) const {
  if (id < 0 || id >= data_->set.size()) return -1;
  return data_->BestSuccessor(id);
}

}  // namespace foothold::kstep
