#include "recovery_query.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "args.h"
#include "text.h"
#include "text/json_text.h"
#include "text/quote.h"

namespace foothold::cli {
namespace {

using nlohmann::json;

// A configuration is a few numbers: a file of more is not one.
constexpr std::size_t kMaxConfigurationBytes = 1 << 20;

absl::Status Numbers(const json& arr, const std::string& field, v1::Configuration* out) {
  if (!arr.is_array() || arr.empty()) {
    return absl::InvalidArgumentError(field + " must be an array of numbers [x, z, pitch, q...]");
  }
  for (std::size_t i = 0; i < arr.size(); ++i) {
    if (!arr[i].is_number() || !std::isfinite(arr[i].get<double>())) {
      return absl::InvalidArgumentError(field + "[" + std::to_string(i) +
                                        "] must be a finite number");
    }
    out->add_q(arr[i].get<double>());
  }
  return absl::OkStatus();
}

absl::Status ConfigurationFile(const std::string& flag, const std::string& path,
                               v1::Configuration* out) {
  absl::StatusOr<std::string> text = ReadInputFile("", path, kMaxConfigurationBytes);
  if (!text.ok()) {
    // Keeps its code: a file that cannot be read is exit 1 like every unreadable input, a
    // directory given as a file is a bad command line (2).
    return absl::Status(text.status().code(), flag + ": " + std::string(text.status().message()));
  }
  return ConfigurationFromText(flag, QuotePath(path), *text, out);
}

absl::Status Limit(const std::string& joint, double nm, const std::string& field,
                   v1::RecoveryQuery* out) {
  if (joint.empty()) return absl::InvalidArgumentError(field + ": the joint name is empty");
  if (out->torque_limits().count(joint)) {
    return absl::InvalidArgumentError(field + ": joint " + QuoteText(joint) + " is given twice");
  }
  (*out->mutable_torque_limits())[joint] = nm;
  return absl::OkStatus();
}

}  // namespace

absl::Status ConfigurationFromText(const std::string& flag, const std::string& where,
                                   std::string_view text, v1::Configuration* out) {
  absl::StatusOr<json> parsed = ParseJsonText(text);
  if (!parsed.ok()) {
    return absl::InvalidArgumentError(flag + ": " + where + " is " +
                                      std::string(parsed.status().message()));
  }
  json doc = *std::move(parsed);
  if (doc.is_object() && doc.contains("q")) doc = doc["q"];
  return Numbers(doc, flag + " " + where, out);
}

absl::Status RecoveryQueryFromFlags(const RecoveryFlags& flags, v1::RecoveryQuery* out) {
  // A name is letters only; anything else is a configuration file.
  const std::string& start = flags.start;
  const bool named =
      !start.empty() && start.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string::npos;
  if (named) {
    out->set_start_named(start);
  } else if (absl::Status s = ConfigurationFile("--start", start, out->mutable_start_q());
             !s.ok()) {
    return s;
  }
  if (flags.goal != "standing") {
    if (absl::Status s = ConfigurationFile("--goal", flags.goal, out->mutable_goal_q()); !s.ok())
      return s;
  }
  for (const std::string& t : flags.torque_limits) {
    const std::size_t eq = t.find('=');
    if (eq == std::string::npos) {
      return absl::InvalidArgumentError("--torque-limit must be JOINT=NM, got " + QuoteText(t));
    }
    absl::StatusOr<double> nm =
        ParseNumber("--torque-limit " + QuoteText(t.substr(0, eq)), t.substr(eq + 1));
    if (!nm.ok()) return nm.status();
    if (absl::Status s = Limit(t.substr(0, eq), *nm, "--torque-limit", out); !s.ok()) return s;
  }
  // Optional numbers: parsed here, range-checked by the server (which knows the map).
  const std::pair<const std::optional<std::string>*, void (v1::RecoveryQuery::*)(double)>
      numbers[] = {{&flags.resolution, &v1::RecoveryQuery::set_resolution},
                   {&flags.upright_tolerance, &v1::RecoveryQuery::set_upright_tolerance_deg},
                   {&flags.stability_margin, &v1::RecoveryQuery::set_stability_margin},
                   {&flags.settle_tolerance, &v1::RecoveryQuery::set_settle_tolerance}};
  const char* names[] = {"--resolution", "--upright-tolerance", "--stability-margin",
                         "--settle-tolerance"};
  for (std::size_t i = 0; i < std::size(numbers); ++i) {
    if (!numbers[i].first->has_value()) continue;
    absl::StatusOr<double> v = ParseNumber(names[i], **numbers[i].first);
    if (!v.ok()) return v.status();
    (out->*numbers[i].second)(*v);
  }
  return absl::OkStatus();
}

absl::Status RecoveryQueryFromJson(const json& doc, v1::RecoveryQuery* out) {
  for (const auto& [key, value] : doc.items()) {
    if (key != "id" && key != "start" && key != "goal" && key != "torque_limits" &&
        key != "resolution" && key != "upright_tolerance_deg" && key != "stability_margin" &&
        key != "settle_tolerance" && key != "grow") {
      return absl::InvalidArgumentError(
          "unknown field " + QuoteText(key) +
          " (expected id, start, goal, torque_limits, resolution, upright_tolerance_deg, "
          "stability_margin, settle_tolerance, grow)");
    }
  }
  if (doc.contains("grow")) {
    if (!doc["grow"].is_boolean()) return absl::InvalidArgumentError("grow must be true or false");
    out->set_grow(doc["grow"].get<bool>());
  }
  if (!doc.contains("start")) return absl::InvalidArgumentError("start is missing");
  const json& start = doc["start"];
  if (start.is_string()) {
    out->set_start_named(start.get<std::string>());
  } else if (absl::Status s = Numbers(start, "start", out->mutable_start_q()); !s.ok()) {
    return s;
  }
  if (doc.contains("goal")) {
    const json& goal = doc["goal"];
    if (goal.is_string()) {
      if (goal.get<std::string>() != "standing") {
        return absl::InvalidArgumentError("goal must be \"standing\" or [q...]");
      }
    } else if (absl::Status s = Numbers(goal, "goal", out->mutable_goal_q()); !s.ok()) {
      return s;
    }
  }
  if (doc.contains("torque_limits")) {
    const json& limits = doc["torque_limits"];
    if (!limits.is_object()) {
      return absl::InvalidArgumentError("torque_limits must be an object {\"joint\": Nm}");
    }
    for (const auto& [joint, nm] : limits.items()) {
      if (!nm.is_number()) {
        return absl::InvalidArgumentError("torque_limits." + QuoteText(joint) +
                                          " must be a number");
      }
      if (absl::Status s = Limit(joint, nm.get<double>(), "torque_limits", out); !s.ok()) return s;
    }
  }
  const std::pair<const char*, void (v1::RecoveryQuery::*)(double)> numbers[] = {
      {"resolution", &v1::RecoveryQuery::set_resolution},
      {"upright_tolerance_deg", &v1::RecoveryQuery::set_upright_tolerance_deg},
      {"stability_margin", &v1::RecoveryQuery::set_stability_margin},
      {"settle_tolerance", &v1::RecoveryQuery::set_settle_tolerance}};
  for (const auto& [field, set] : numbers) {
    if (!doc.contains(field)) continue;
    if (!doc[field].is_number())
      return absl::InvalidArgumentError(std::string(field) + " must be a number");
    (out->*set)(doc[field].get<double>());
  }
  return absl::OkStatus();
}

}  // namespace foothold::cli
