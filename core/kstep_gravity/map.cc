#include "core/kstep_gravity/map.h"

#include <cmath>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "core/kstep/discretize.h"
#include "core/kstep/goal_disc.h"
#include "core/kstep/human_bytes.h"
#include "core/kstep_gravity/map_data.h"
#include "core/kstep_gravity/plan_query.h"

namespace foothold::kstep_gravity {
namespace internal {
using kstep::internal::HumanBytes;

namespace {

// Bytes per candidate (from, bin, to, branch) at the peak of a build, an upper bound: the
// trajectory (64), its angles and arrival speed (24), label and index (16 + 16 + 8 + 4), the
// open list (8), the candidate bit; vector growth doubles the trajectory arrays at worst.
constexpr double kBytesPerCandidate = 240.0;
constexpr int kMaxSpeedBins = 64;

absl::Status ValidateParams(const MapParams& p) {
  if (p.theta_max_rad && (!std::isfinite(*p.theta_max_rad) || *p.theta_max_rad < 0.0 ||
                          *p.theta_max_rad >= kstep::kPi / 2)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("theta_max_rad must be in [0, pi/2), got %g", *p.theta_max_rad));
  }
  if (p.speed_bins < 1 || p.speed_bins > kMaxSpeedBins) {
    return absl::InvalidArgumentError(absl::StrFormat("speed_bins must be between 1 and %d, got %d",
                                                      kMaxSpeedBins, p.speed_bins));
  }
  if (!std::isfinite(p.speed_min) || !(p.speed_min > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("speed_min must be finite and > 0, got %g", p.speed_min));
  }
  if (!std::isfinite(p.speed_max) || p.speed_max < p.speed_min) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "speed_max must be finite and >= speed_min (%g), got %g", p.speed_min, p.speed_max));
  }
  if (p.speed_bins == 1 && p.speed_max != p.speed_min) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "speed_max (%g) must equal speed_min (%g) when speed_bins is 1", p.speed_max, p.speed_min));
  }
  if (!std::isfinite(p.dv_max) || p.dv_max < 0.0) {
    return absl::InvalidArgumentError(
        absl::StrFormat("dv_max must be finite and >= 0, got %g", p.dv_max));
  }
  if (!std::isfinite(p.gravity.x()) || !std::isfinite(p.gravity.y()) ||
      !std::isfinite(p.gravity.squaredNorm())) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "gravity must be a finite vector, got (%g, %g)", p.gravity.x(), p.gravity.y()));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::unique_ptr<MapData>> PrepareMapData(const geometry::Surface& surface,
                                                        const MapParams& params,
                                                        std::size_t max_bytes) {
  if (absl::Status status = ValidateParams(params); !status.ok()) return status;
  absl::StatusOr<std::vector<int64_t>> counts = kstep::CountPointsPerLoop(surface, params.ds);
  if (!counts.ok()) return counts.status();
  int64_t num_points = 0;
  for (int64_t count : *counts) num_points += count;
  const double needed = Map::EstimatedBuildBytes(num_points, params);
  if (needed > static_cast<double>(max_bytes)) {
    return absl::ResourceExhaustedError(absl::StrFormat(
        "ds=%g gives N=%d discretised points; with %d speed bins that is up to %.3g "
        "trajectories, and building the map would need about %s, more than max_bytes=%s",
        params.ds, num_points, params.speed_bins, needed / kBytesPerCandidate, HumanBytes(needed),
        HumanBytes(static_cast<double>(max_bytes))));
  }
  if (absl::Status status = kstep::ValidateGoal(surface, params.goal); !status.ok()) {
    return status;
  }
  auto data = std::make_unique<MapData>(surface, params);
  data->loop_counts = *std::move(counts);
  data->points = kstep::DiscretizeLoops(data->surface, data->loop_counts);
  for (const geometry::SurfacePoint& p : data->points) {
    data->mirror.push_back(kstep::MirrorAngle(p.normal));
    data->theta.push_back(data->ThetaOfLoop(p.loop));
  }
  for (int b = 0; b < params.speed_bins; ++b) {
    data->speeds.push_back(params.speed_bins == 1
                               ? params.speed_min
                               : params.speed_min + (params.speed_max - params.speed_min) * b /
                                                        (params.speed_bins - 1));
  }
  data->branches = data->zero_gravity() ? 1 : 2;
  return data;
}

}  // namespace internal

double Map::EstimatedBuildBytes(int64_t num_points, const MapParams& params) {
  const double n = static_cast<double>(num_points);
  const bool straight = params.gravity.x() == 0.0 && params.gravity.y() == 0.0;
  const double candidates = n * n * params.speed_bins * (straight ? 1.0 : 2.0);
  return candidates * internal::kBytesPerCandidate + n * 256.0;
}

namespace {

std::size_t MemoryOf(const internal::MapData& d) {
  return d.trajectories.size() * (sizeof(Trajectory) + 3 * sizeof(double)) +
         d.valid.size() * sizeof(uint64_t) + d.departures.memory_bytes() +
         d.points.size() * (sizeof(geometry::SurfacePoint) + 2 * sizeof(double));
}

internal::StopCheck MakeCheck(const BuildOptions& options) {
  return [&options](double fraction) -> absl::Status {
    if (absl::Status stop = options.stop.Status("k-step gravity map build"); !stop.ok()) {
      return stop;
    }
    if (options.progress) options.progress(std::min(1.0, fraction));
    return absl::OkStatus();
  };
}

}  // namespace

absl::StatusOr<Map> Map::Build(const geometry::Surface& surface, const MapParams& params,
                               const BuildOptions& options) {
  absl::StatusOr<std::unique_ptr<internal::MapData>> data =
      internal::PrepareMapData(surface, params, options.max_bytes);
  if (!data.ok()) return data.status();
  const internal::StopCheck check = MakeCheck(options);
  if (absl::Status s = internal::FindFreeFlights(**data, check); !s.ok()) return s;
  if (absl::Status s = internal::MakeTrajectories(**data); !s.ok()) return s;
  if (absl::Status s = internal::AssignKSteps(**data, check); !s.ok()) return s;
  (*data)->memory_bytes = MemoryOf(**data);
  if (options.progress) options.progress(1.0);
  return Map(std::shared_ptr<const internal::MapData>(*std::move(data)));
}

absl::Status Map::Check(const geometry::Surface& surface, const MapParams& params,
                        std::size_t max_bytes) {
  if (absl::Status status = internal::ValidateParams(params); !status.ok()) return status;
  absl::StatusOr<std::vector<int64_t>> counts = kstep::CountPointsPerLoop(surface, params.ds);
  if (!counts.ok()) return counts.status();
  int64_t num_points = 0;
  for (int64_t count : *counts) num_points += count;
  const double needed = EstimatedBuildBytes(num_points, params);
  if (needed > static_cast<double>(max_bytes)) {
    return absl::ResourceExhaustedError(absl::StrFormat(
        "ds=%g gives N=%d discretised points; with %d speed bins building the map would need "
        "about %s, more than max_bytes=%s",
        params.ds, num_points, params.speed_bins, internal::HumanBytes(needed),
        internal::HumanBytes(static_cast<double>(max_bytes))));
  }
  return kstep::ValidateGoal(surface, params.goal);
}

Map::Map(std::shared_ptr<const internal::MapData> data) : data_(std::move(data)) {}

const MapParams& Map::params() const { return data_->params; }
const geometry::Surface& Map::surface() const { return data_->surface; }
const std::vector<geometry::SurfacePoint>& Map::points() const { return data_->points; }
const std::vector<Trajectory>& Map::trajectories() const { return data_->trajectories; }
double Map::speed(int bin) const { return data_->speeds.at(static_cast<size_t>(bin)); }
int Map::num_unreachable() const { return data_->num_unreachable; }
int Map::k_max() const { return data_->k_max; }
std::size_t Map::memory_bytes() const { return data_->memory_bytes; }
double Map::theta_at(int point) const { return data_->theta.at(static_cast<size_t>(point)); }
bool Map::Reachable(int id, int next) const { return data_->Reachable(id, next); }
int Map::BestSuccessor(int id) const { return data_->BestSuccessor(id); }

absl::StatusOr<Plan> Map::PlanFrom(const Vec2& start, const Vec2& velocity) const {
  return internal::PlanFromMap(*data_, start, velocity);
}

}  // namespace foothold::kstep_gravity
