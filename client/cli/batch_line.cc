#include "batch_line.h"

#include <cmath>

#include "recovery_query.h"
#include "text/json_text.h"
#include "text/quote.h"

namespace foothold::cli {
namespace {

using nlohmann::json;

absl::StatusOr<double> Component(const json& arr, std::size_t i, const std::string& field) {
  if (!arr[i].is_number()) return absl::InvalidArgumentError(field + " must be [x, y] numbers");
  const double v = arr[i].get<double>();
  if (!std::isfinite(v)) return absl::InvalidArgumentError(field + " must be finite");
  return v;
}

absl::Status ParseVec(const json& doc, const std::string& field, v1::Vec2* out) {
  if (!doc.contains(field)) return absl::InvalidArgumentError(field + " is missing");
  const json& arr = doc[field];
  if (!arr.is_array() || arr.size() != 2) {
    return absl::InvalidArgumentError(field + " must be [x, y], got " + QuoteText(arr.dump()));
  }
  absl::StatusOr<double> x = Component(arr, 0, field);
  if (!x.ok()) return x.status();
  absl::StatusOr<double> y = Component(arr, 1, field);
  if (!y.ok()) return y.status();
  out->set_x(*x);
  out->set_y(*y);
  return absl::OkStatus();
}

}  // namespace

absl::Status ParseBatchLine(const std::string& line, const std::string& map, std::size_t lineno,
                            v1::PlanBatchItem* item, json* id) {
  absl::StatusOr<json> parsed = ParseJsonText(line);
  if (!parsed.ok()) {
    return absl::InvalidArgumentError("line " + std::to_string(lineno) + " is " +
                                      std::string(parsed.status().message()));
  }
  const json doc = *std::move(parsed);
  if (!doc.is_object()) {
    return absl::InvalidArgumentError("line " + std::to_string(lineno) + " is not a JSON object");
  }
  if (doc.contains("id")) *id = doc["id"];
  if (!doc.contains("id") || !(id->is_string() || id->is_number_integer())) {
    return absl::InvalidArgumentError("line " + std::to_string(lineno) +
                                      (doc.contains("id")
                                           ? ": id must be a string or an integer"
                                           : ": no id (give \"id\": a string or an integer)"));
  }
  item->set_id(id->is_string() ? id->get<std::string>() : id->dump());
  item->mutable_request()->set_map(map);
  // A recovery query has no direction (its start is a named pose or a configuration, which
  // has more than two numbers: a two-number start is a K-step point missing its direction).
  const bool kstep_start =
      doc.contains("start") && doc["start"].is_array() && doc["start"].size() == 2;
  if (doc.contains("velocity")) {  // a kstep-gravity query
    for (const auto& [key, value] : doc.items()) {
      if (key != "id" && key != "start" && key != "velocity") {
        return absl::InvalidArgumentError("unknown field " + QuoteText(key) +
                                          " (expected id, start, velocity)");
      }
    }
    v1::KStepGravityQuery* q = item->mutable_request()->mutable_kstep_gravity();
    absl::Status s = ParseVec(doc, "start", q->mutable_start());
    if (s.ok()) s = ParseVec(doc, "velocity", q->mutable_velocity());
    return s;
  }
  if (!doc.contains("direction") && !kstep_start) {
    return RecoveryQueryFromJson(doc, item->mutable_request()->mutable_recovery());
  }
  for (const auto& [key, value] : doc.items()) {
    if (key != "id" && key != "start" && key != "direction") {
      return absl::InvalidArgumentError("unknown field " + QuoteText(key) +
                                        " (expected id, start, direction)");
    }
  }
  v1::KStepQuery* q = item->mutable_request()->mutable_kstep();
  absl::Status s = ParseVec(doc, "start", q->mutable_start());
  if (s.ok()) s = ParseVec(doc, "direction", q->mutable_direction());
  return s;
}

}  // namespace foothold::cli
