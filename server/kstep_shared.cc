#include "server/kstep_shared.h"

#include <fmt/format.h>

#include "server/validate.h"

namespace foothold::server {

absl::Status CheckQueryKind(const v1::PlanRequest& request, v1::PlanRequest::QueryCase expected,
                            std::string_view query, std::string_view map_kind) {
  if (request.query_case() == expected) return absl::OkStatus();
  return absl::InvalidArgumentError(fmt::format(
      "query must be {} for map '{}' ({}), got {}", query, request.map(), map_kind,
      request.query_case() == v1::PlanRequest::QUERY_NOT_SET ? "no query" : "another kind"));
}

absl::Status CheckVec2(std::string_view field, bool present, const v1::Vec2& v) {
  if (!present) return absl::InvalidArgumentError(fmt::format("{} is missing", field));
  return ValidateVec2(field, v);
}

std::optional<v1::KStepStats> KStepStatsFromJson(std::string_view stats_json) {
  nlohmann::json j = nlohmann::json::parse(stats_json, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return std::nullopt;
  v1::KStepStats s;
  s.set_num_points(j.value("num_points", 0));
  s.set_num_trajectories(j.value("num_trajectories", 0));
  s.set_num_unreachable(j.value("num_unreachable", 0));
  s.set_k_max(j.value("k_max", 0));
  return s;
}

void ExportGoal(const kstep::Goal& goal, v1::Disc* out) {
  out->mutable_center()->set_x(goal.center.x());
  out->mutable_center()->set_y(goal.center.y());
  out->set_radius(goal.radius);
}

void ExportPoints(const std::vector<geometry::SurfacePoint>& points,
                  google::protobuf::RepeatedPtrField<v1::KStepPoint>* out) {
  out->Reserve(static_cast<int>(points.size()));
  for (const geometry::SurfacePoint& sp : points) {
    v1::KStepPoint* pt = out->Add();
    pt->set_x(sp.position.x());
    pt->set_y(sp.position.y());
    pt->set_nx(sp.normal.x());
    pt->set_ny(sp.normal.y());
  }
}

}  // namespace foothold::server
