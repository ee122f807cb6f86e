#include "server/kstep_gravity_kind.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "server/kstep_shared.h"
#include "server/validate.h"

namespace foothold::server::kstep_gravity_kind {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

kstep_gravity::MapParams ToParams(const storage::KStepGravitySpec& spec) {
  kstep_gravity::MapParams p;
  p.ds = spec.ds;
  if (spec.theta_max_deg) p.theta_max_rad = *spec.theta_max_deg * kDeg;
  p.goal.center = geometry::Vec2(spec.goal_x, spec.goal_y);
  p.goal.radius = spec.goal_radius;
  p.speed_bins = spec.speed_bins;
  p.speed_min = spec.speed_min;
  p.speed_max = spec.speed_max;
  p.dv_max = spec.dv_max;
  p.gravity = geometry::Vec2(spec.gravity_x, spec.gravity_y);
  return p;
}

void SetVec2(const geometry::Vec2& v, v1::Vec2* out) {
  out->set_x(v.x());
  out->set_y(v.y());
}

// The checks that need only the numbers, naming the field.
absl::Status CheckNumbers(const v1::KStepGravityParams& params) {
  if (!std::isfinite(params.ds()) || params.ds() <= 0) {
    return absl::InvalidArgumentError(
        fmt::format("spec.kstep_gravity.ds must be a finite number > 0, got {}", params.ds()));
  }
  if (params.has_theta_max_deg()) {
    const double t = params.theta_max_deg();
    if (!std::isfinite(t) || t < 0 || t >= 90) {
      return absl::InvalidArgumentError(
          fmt::format("spec.kstep_gravity.theta_max_deg must be in [0, 90), got {}", t));
    }
  }
  if (!params.has_goal()) return absl::InvalidArgumentError("spec.kstep_gravity.goal is missing");
  if (absl::Status s = ValidateVec2("spec.kstep_gravity.goal.center", params.goal().center());
      !s.ok()) {
    return s;
  }
  const double r = params.goal().radius();
  if (!std::isfinite(r) || r <= 0) {
    return absl::InvalidArgumentError(
        fmt::format("spec.kstep_gravity.goal.radius must be a finite number > 0, got {}", r));
  }
  if (params.has_gravity()) {
    return ValidateVec2("spec.kstep_gravity.gravity", params.gravity());
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<storage::KStepGravitySpec> SpecFromProto(const v1::KStepGravityParams& params,
                                                        const geometry::Surface& surface,
                                                        std::size_t max_bytes) {
  if (absl::Status s = CheckNumbers(params); !s.ok()) return s;
  storage::KStepGravitySpec spec;
  spec.ds = params.ds();
  if (params.has_theta_max_deg()) spec.theta_max_deg = params.theta_max_deg();
  spec.goal_x = params.goal().center().x();
  spec.goal_y = params.goal().center().y();
  spec.goal_radius = params.goal().radius();
  spec.speed_bins = params.speed_bins();
  spec.speed_min = params.speed_min();
  spec.speed_max = params.speed_max();
  spec.dv_max = params.dv_max();
  if (params.has_gravity()) {
    spec.gravity_x = params.gravity().x();
    spec.gravity_y = params.gravity().y();
  }
  // The core names the parameter (speed_bins, speed_min, ..., the goal, the size).
  if (absl::Status check = kstep_gravity::Map::Check(surface, ToParams(spec), max_bytes);
      !check.ok()) {
    if (absl::IsResourceExhausted(check)) {
      return absl::ResourceExhaustedError(
          fmt::format("spec.kstep_gravity.ds/speed_bins: {}", check.message()));
    }
    return absl::Status(check.code(), fmt::format("spec.kstep_gravity: {}", check.message()));
  }
  return spec;
}

void SpecToProto(const storage::KStepGravitySpec& spec, v1::KStepGravityParams* out) {
  out->set_ds(spec.ds);
  if (spec.theta_max_deg) out->set_theta_max_deg(*spec.theta_max_deg);
  out->mutable_goal()->mutable_center()->set_x(spec.goal_x);
  out->mutable_goal()->mutable_center()->set_y(spec.goal_y);
  out->mutable_goal()->set_radius(spec.goal_radius);
  out->set_speed_bins(spec.speed_bins);
  out->set_speed_min(spec.speed_min);
  out->set_speed_max(spec.speed_max);
  out->set_dv_max(spec.dv_max);
  out->mutable_gravity()->set_x(spec.gravity_x);
  out->mutable_gravity()->set_y(spec.gravity_y);
}

absl::StatusOr<BuiltMap> Build(const geometry::Surface& surface,
                               const storage::KStepGravitySpec& spec, const BuildControl& control) {
  return BuildKStepMap<kstep_gravity::Map, kstep_gravity::BuildOptions>(surface, ToParams(spec),
                                                                        control);
}

absl::StatusOr<kstep_gravity::Map> Load(std::string_view blob, const geometry::Surface& surface) {
  return kstep_gravity::Map::Deserialize(blob, surface);
}

absl::StatusOr<v1::PlanResponse> Plan(const kstep_gravity::Map& map,
                                      const v1::PlanRequest& request) {
  absl::Status ok = CheckQueryKind(request, v1::PlanRequest::kKstepGravity, "kstep_gravity",
                                   "a kstep-gravity map");
  const v1::KStepGravityQuery& q = request.kstep_gravity();
  if (ok.ok()) ok = CheckVec2("kstep_gravity.start", q.has_start(), q.start());
  if (ok.ok()) ok = CheckVec2("kstep_gravity.velocity", q.has_velocity(), q.velocity());
  if (!ok.ok()) return ok;
  const geometry::Vec2 v(q.velocity().x(), q.velocity().y());
  if (!(v.norm() > 1e-12) || !(v.norm() < 1e6)) {
    return absl::InvalidArgumentError(fmt::format(
        "kstep_gravity.velocity must be non-zero and below 1e6 m/s, got ({}, {})", v.x(), v.y()));
  }
  absl::StatusOr<kstep_gravity::Plan> plan =
      map.PlanFrom(geometry::Vec2(q.start().x(), q.start().y()), v);
  if (!plan.ok()) {
    return absl::Status(plan.status().code(),
                        fmt::format("kstep_gravity: {}", plan.status().message()));
  }
  v1::PlanResponse response;
  v1::KStepGravityPlan* out = response.mutable_kstep_gravity();
  out->set_feasible(plan->feasible);
  out->set_reason(plan->reason);
  out->set_contacts(plan->contacts);
  out->set_time(plan->time);
  SetVec2(map.params().gravity, out->mutable_gravity());
  for (const kstep_gravity::Flight& f : plan->flights) {
    v1::BallisticFlight* b = out->add_flights();
    SetVec2(f.from, b->mutable_from());
    SetVec2(f.launch_velocity, b->mutable_launch_velocity());
    b->set_duration(f.duration);
    SetVec2(f.to, b->mutable_to());
    SetVec2(f.arrival_velocity, b->mutable_arrival_velocity());
  }
  return response;
}

void Export(const kstep_gravity::Map& map, v1::KStepGravityExport* out) {
  const kstep_gravity::MapParams& p = map.params();
  v1::KStepGravityParams* params = out->mutable_params();
  params->set_ds(p.ds);
  if (p.theta_max_rad) params->set_theta_max_deg(*p.theta_max_rad / kDeg);
  ExportGoal(p.goal, params->mutable_goal());
  params->set_speed_bins(p.speed_bins);
  params->set_speed_min(p.speed_min);
  params->set_speed_max(p.speed_max);
  params->set_dv_max(p.dv_max);
  SetVec2(p.gravity, params->mutable_gravity());
  for (int b = 0; b < p.speed_bins; ++b) out->add_speeds(map.speed(b));
  ExportPoints(map.points(), out->mutable_points());
  out->mutable_trajectories()->Reserve(static_cast<int>(map.trajectories().size()));
  for (const kstep_gravity::Trajectory& t : map.trajectories()) {
    v1::KStepGravityTrajectory* tr = out->add_trajectories();
    tr->set_from(t.from);
    tr->set_to(t.to);
    tr->set_speed_bin(t.speed_bin);
    tr->set_branch(static_cast<int>(t.branch));
    if (t.k != kstep_gravity::kUnreachable) tr->set_k(t.k);
    SetVec2(t.launch_velocity, tr->mutable_launch_velocity());
    tr->set_flight_time(t.flight_time);
  }
}

void StatsToRecord(std::string_view stats_json, v1::MapRecord* out) {
  if (std::optional<v1::KStepStats> stats = KStepStatsFromJson(stats_json)) {
    *out->mutable_kstep_gravity_stats() = *std::move(stats);
  }
}

}  // namespace foothold::server::kstep_gravity_kind
