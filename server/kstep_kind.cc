#include "server/kstep_kind.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "server/kstep_shared.h"
#include "server/validate.h"

namespace foothold::server::kstep_kind {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMaxDs = 100.0;                               // m
constexpr double kMinGoalRadius = 1e-3, kMaxGoalRadius = 1e6;  // m

kstep::MapParams ToParams(const storage::KStepSpec& spec) {
  kstep::MapParams p;
  p.ds = spec.ds;
  if (spec.theta_max_deg) p.theta_max_rad = *spec.theta_max_deg * kDeg;
  p.goal.center = geometry::Vec2(spec.goal_x, spec.goal_y);
  p.goal.radius = spec.goal_radius;
  return p;
}

}  // namespace

absl::StatusOr<storage::KStepSpec> SpecFromProto(const v1::KStepParams& params,
                                                 const geometry::Surface& surface,
                                                 std::size_t max_bytes) {
  storage::KStepSpec spec;
  // A tiny ds is refused below by the size check, saying how much it would need.
  if (!(params.ds() > 0 && params.ds() <= kMaxDs)) {
    return absl::InvalidArgumentError(
        fmt::format("spec.kstep.ds must be in (0, {}] m, got {}", kMaxDs, params.ds()));
  }
  spec.ds = params.ds();
  if (params.has_theta_max_deg()) {
    const double t = params.theta_max_deg();
    if (!std::isfinite(t) || t < 0 || t >= 90) {
      return absl::InvalidArgumentError(
          fmt::format("spec.kstep.theta_max_deg must be in [0, 90), got {}", t));
    }
    spec.theta_max_deg = t;
  }
  if (!params.has_goal()) return absl::InvalidArgumentError("spec.kstep.goal is missing");
  absl::Status center = ValidateVec2("spec.kstep.goal.center", params.goal().center());
  if (!center.ok()) return center;
  const double r = params.goal().radius();
  if (!(r >= kMinGoalRadius && r <= kMaxGoalRadius)) {
    return absl::InvalidArgumentError(fmt::format(
        "spec.kstep.goal.radius must be in [{}, {}] m, got {}", kMinGoalRadius, kMaxGoalRadius, r));
  }
  spec.goal_x = params.goal().center().x();
  spec.goal_y = params.goal().center().y();
  spec.goal_radius = r;
  if (!surface.InFreeSpace(geometry::Vec2(spec.goal_x, spec.goal_y))) {
    return absl::InvalidArgumentError(
        fmt::format("spec.kstep.goal.center ({}, {}) is not in the free space of surface '{}'",
                    spec.goal_x, spec.goal_y, surface.name()));
  }
  // The rest of what a build would reject (a goal disc reaching a wall, no closed loop, a map
  // too big for max_bytes, saying how much it would need), before any record is made.
  if (absl::Status check = kstep::Map::Check(surface, ToParams(spec), max_bytes); !check.ok()) {
    if (absl::IsInvalidArgument(check)) {
      return absl::InvalidArgumentError(fmt::format("spec.kstep: {}", check.message()));
    }
    if (absl::IsResourceExhausted(check)) {  // the size follows from ds
      return absl::ResourceExhaustedError(fmt::format("spec.kstep.ds: {}", check.message()));
    }
    return check;
  }
  return spec;
}

void SpecToProto(const storage::KStepSpec& spec, v1::KStepParams* out) {
  out->set_ds(spec.ds);
  if (spec.theta_max_deg) out->set_theta_max_deg(*spec.theta_max_deg);
  out->mutable_goal()->mutable_center()->set_x(spec.goal_x);
  out->mutable_goal()->mutable_center()->set_y(spec.goal_y);
  out->mutable_goal()->set_radius(spec.goal_radius);
}

absl::StatusOr<BuiltMap> Build(const geometry::Surface& surface, const storage::KStepSpec& spec,
                               const BuildControl& control) {
  return BuildKStepMap<kstep::Map, kstep::BuildOptions>(surface, ToParams(spec), control);
}

absl::StatusOr<kstep::Map> Load(std::string_view blob, const geometry::Surface& surface) {
  return kstep::Map::Deserialize(blob, surface);
}

absl::StatusOr<v1::PlanResponse> Plan(const kstep::Map& map, const v1::PlanRequest& request) {
  absl::Status ok = CheckQueryKind(request, v1::PlanRequest::kKstep, "kstep", "a kstep map");
  const v1::KStepQuery& q = request.kstep();
  if (ok.ok()) ok = CheckVec2("kstep.start", q.has_start(), q.start());
  if (ok.ok()) ok = CheckVec2("kstep.direction", q.has_direction(), q.direction());
  if (!ok.ok()) return ok;
  const geometry::Vec2 dir(q.direction().x(), q.direction().y());
  if (!(dir.norm() > 1e-12)) {
    return absl::InvalidArgumentError(
        fmt::format("kstep.direction must be non-zero, got ({}, {})", dir.x(), dir.y()));
  }
  absl::StatusOr<kstep::Plan> plan =
      map.PlanFrom(geometry::Vec2(q.start().x(), q.start().y()), dir);
  if (!plan.ok()) return plan.status();
  v1::PlanResponse response;
  v1::KStepPlan* out = response.mutable_kstep();
  out->set_feasible(plan->feasible);
  out->set_reason(plan->reason);
  out->set_contacts(plan->contacts);
  out->set_length(plan->length);
  for (const geometry::Vec2& p : plan->points) {
    v1::Vec2* v = out->add_points();
    v->set_x(p.x());
    v->set_y(p.y());
  }
  return response;
}

void Export(const kstep::Map& map, v1::KStepExport* out) {
  const kstep::MapParams& p = map.params();
  v1::KStepParams* params = out->mutable_params();
  params->set_ds(p.ds);
  if (p.theta_max_rad) params->set_theta_max_deg(*p.theta_max_rad / kDeg);
  ExportGoal(p.goal, params->mutable_goal());
  ExportPoints(map.points(), out->mutable_points());
  out->mutable_trajectories()->Reserve(static_cast<int>(map.trajectories().size()));
  for (const kstep::Trajectory& t : map.trajectories()) {
    v1::KStepTrajectory* tr = out->add_trajectories();
    tr->set_from(t.from);
    tr->set_to(t.to);
    if (t.k != kstep::kUnreachable) tr->set_k(t.k);
  }
}

void StatsToRecord(std::string_view stats_json, v1::MapRecord* out) {
  if (std::optional<v1::KStepStats> stats = KStepStatsFromJson(stats_json)) {
    *out->mutable_kstep_stats() = *std::move(stats);
  }
}

}  // namespace foothold::server::kstep_kind
