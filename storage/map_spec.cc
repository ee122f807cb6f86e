#include "storage/map_spec.h"

#include <nlohmann/json.hpp>

#include "absl/strings/str_cat.h"

namespace foothold::storage {
namespace {

using nlohmann::json;

// nlohmann::json keeps keys sorted and prints doubles with round-trip precision, which is
// what makes the form canonical.
json ToJson(const KStepSpec& s) {
  json j;
  j["ds"] = s.ds;
  j["theta_max_deg"] = s.theta_max_deg ? json(*s.theta_max_deg) : json(nullptr);
  j["goal"] = {{"x", s.goal_x}, {"y", s.goal_y}, {"radius", s.goal_radius}};
  return j;
}

absl::StatusOr<KStepSpec> KStepFromJson(const json& j) {
  try {
    KStepSpec s;
    s.ds = j.at("ds").get<double>();
    if (!j.at("theta_max_deg").is_null()) s.theta_max_deg = j.at("theta_max_deg").get<double>();
    const json& goal = j.at("goal");
    s.goal_x = goal.at("x").get<double>();
    s.goal_y = goal.at("y").get<double>();
    s.goal_radius = goal.at("radius").get<double>();
    return s;
  } catch (const json::exception& e) {
    return absl::DataLossError(absl::StrCat("stored kstep parameters are malformed: ", e.what()));
  }
}

json ToJson(const KStepGravitySpec& s) {
  json j = ToJson(KStepSpec{s.ds, s.theta_max_deg, s.goal_x, s.goal_y, s.goal_radius});
  j["speed_bins"] = s.speed_bins;
  j["speed_min"] = s.speed_min;
  j["speed_max"] = s.speed_max;
  j["dv_max"] = s.dv_max;
  j["gravity"] = {{"x", s.gravity_x}, {"y", s.gravity_y}};
  return j;
}

absl::StatusOr<KStepGravitySpec> KStepGravityFromJson(const json& j) {
  absl::StatusOr<KStepSpec> base = KStepFromJson(j);
  if (!base.ok()) return base.status();
  try {
    KStepGravitySpec s;
    s.ds = base->ds;
    s.theta_max_deg = base->theta_max_deg;
    s.goal_x = base->goal_x;
    s.goal_y = base->goal_y;
    s.goal_radius = base->goal_radius;
    s.speed_bins = j.at("speed_bins").get<int>();
    s.speed_min = j.at("speed_min").get<double>();
    s.speed_max = j.at("speed_max").get<double>();
    s.dv_max = j.at("dv_max").get<double>();
    s.gravity_x = j.at("gravity").at("x").get<double>();
    s.gravity_y = j.at("gravity").at("y").get<double>();
    return s;
  } catch (const json::exception& e) {
    return absl::DataLossError(
        absl::StrCat("stored kstep-gravity parameters are malformed: ", e.what()));
  }
}

json ToJson(const RecoverySpec& s) {
  json j;
  j["robot"] = s.robot;
  j["lattice_step"] = s.lattice_step;
  j["build_limits"] = s.build_limits;
  j["seed"] = s.seed;
  j["stability_margin"] = s.stability_margin;
  if (s.coarsest_step != 0.0) j["coarsest_step"] = s.coarsest_step;
  return j;
}

absl::StatusOr<RecoverySpec> RecoveryFromJson(const json& j) {
  try {
    RecoverySpec s;
    s.robot = j.at("robot").get<std::string>();
    s.lattice_step = j.at("lattice_step").get<double>();
    s.build_limits = j.at("build_limits").get<std::map<std::string, double>>();
    s.seed = j.at("seed").get<std::uint64_t>();
    s.stability_margin =
        j.contains("stability_margin") ? j.at("stability_margin").get<double>() : 0.0;
    s.coarsest_step = j.contains("coarsest_step") ? j.at("coarsest_step").get<double>() : 0.0;
    return s;
  } catch (const json::exception& e) {
    return absl::DataLossError(
        absl::StrCat("stored recovery parameters are malformed: ", e.what()));
  }
}

}  // namespace

std::string RobotOf(const MapSpec& spec) {
  if (const auto* r = std::get_if<RecoverySpec>(&spec)) return r->robot;
  return "";
}

std::string_view KindName(const MapSpec& spec) {
  struct Visitor {
    std::string_view operator()(const KStepSpec&) const { return "kstep"; }
    std::string_view operator()(const RecoverySpec&) const { return "recovery"; }
    std::string_view operator()(const KStepGravitySpec&) const { return "kstep-gravity"; }
  };
  return std::visit(Visitor{}, spec);
}

std::string SpecToJson(const MapSpec& spec) {
  return std::visit([](const auto& s) { return ToJson(s).dump(); }, spec);
}

absl::StatusOr<MapSpec> SpecFromJson(std::string_view kind, std::string_view text) {
  json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    return absl::DataLossError(
        absl::StrCat("stored ", std::string(kind), " parameters are not a JSON object"));
  }
  if (kind == "kstep") {
    absl::StatusOr<KStepSpec> s = KStepFromJson(j);
    if (!s.ok()) return s.status();
    return MapSpec(*s);
  }
  if (kind == "kstep-gravity") {
    absl::StatusOr<KStepGravitySpec> s = KStepGravityFromJson(j);
    if (!s.ok()) return s.status();
    return MapSpec(*s);
  }
  if (kind == "recovery") {
    absl::StatusOr<RecoverySpec> s = RecoveryFromJson(j);
    if (!s.ok()) return s.status();
    return MapSpec(*s);
  }
  return absl::DataLossError(absl::StrCat("unknown stored map kind '", std::string(kind), "'"));
}

std::string BuildKey(const MapSpec& spec, std::string_view surface_hash,
                     std::string_view robot_hash) {
  if (const auto* r = std::get_if<RecoverySpec>(&spec)) {
    json params = ToJson(*r);
    params.erase("robot");  // the robot enters by content
    return absl::StrCat(std::string(KindName(spec)), ";robot=", std::string(robot_hash),
                        ";surface=", std::string(surface_hash), ";params=", params.dump());
  }
  return absl::StrCat(std::string(KindName(spec)), ";surface=", std::string(surface_hash),
                      ";params=", SpecToJson(spec));
}

}  // namespace foothold::storage
