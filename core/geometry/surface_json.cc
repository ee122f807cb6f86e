// Reading and writing the JSON surface format (see surface_json.h).
#include "core/geometry/surface_json.h"

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "text/json_text.h"
#include "text/quote.h"

namespace foothold::geometry {
namespace {

using nlohmann::json;

// Defaults when neither the surface nor a loop says otherwise (thesis values).
constexpr double kDefaultFriction = 0.6;
constexpr double kDefaultThetaMaxDeg = 15.0;
constexpr std::size_t kMaxDocumentBytes = 8u << 20;

absl::Status Invalid(const std::string& message) { return absl::InvalidArgumentError(message); }

absl::Status CheckKeys(const json& object, const std::set<std::string>& allowed,
                       const std::string& where) {
  for (const auto& [key, value] : object.items()) {
    if (!allowed.contains(key)) {
      return Invalid(absl::StrCat(where, " has unknown field ", QuoteText(key),
                                  " (expected one of: ", absl::StrJoin(allowed, ", "), ")"));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<double> Number(const json& value, const std::string& where) {
  if (!value.is_number()) return Invalid(absl::StrCat(where, " must be a number"));
  return value.get<double>();
}

absl::StatusOr<Vec2> Point(const json& value, const std::string& where) {
  if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) {
    return Invalid(absl::StrCat(where, " must be a point [x, y]"));
  }
  return Vec2(value[0].get<double>(), value[1].get<double>());
}

absl::StatusOr<std::vector<Vec2>> Points(const json& value, const std::string& where) {
  if (!value.is_array()) return Invalid(absl::StrCat(where, " must be an array of points"));
  std::vector<Vec2> points;
  points.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    absl::StatusOr<Vec2> p = Point(value[i], absl::StrCat(where, "[", i, "]"));
    if (!p.ok()) return p.status();
    points.push_back(*p);
  }
  return points;
}

absl::StatusOr<double> OptionalNumber(const json& object, const char* key, double fallback,
                                      const std::string& where) {
  if (!object.contains(key)) return fallback;
  return Number(object[key], absl::StrCat(where, ".", key));
}

absl::StatusOr<Loop> ParseLoop(const json& value, int index, double friction,
                               double theta_max_deg) {
  const std::string where = absl::StrCat("loops[", index, "]");
  if (!value.is_object()) return Invalid(absl::StrCat(where, " must be an object"));
  absl::Status keys = CheckKeys(
      value, {"polygon", "circle", "profile", "free", "friction", "theta_max_deg"}, where);
  if (!keys.ok()) return keys;
  const int shapes =
      value.contains("polygon") + value.contains("circle") + value.contains("profile");
  if (shapes != 1) {
    return Invalid(
        absl::StrCat(where, " must have exactly one of \"polygon\", \"circle\", \"profile\""));
  }
  Loop loop;
  if (value.contains("profile")) {
    loop.shape = LoopShape::kProfile;
    if (value.contains("free") && value["free"] != "left") {
      return Invalid(absl::StrCat(where,
                                  ".free of a profile can only be \"left\" (free space is on "
                                  "the left of the direction of travel)"));
    }
    absl::StatusOr<std::vector<Vec2>> points = Points(value["profile"], where + ".profile");
    if (!points.ok()) return points.status();
    loop.vertices = *std::move(points);
  } else {
    if (!value.contains("free")) {
      return Invalid(absl::StrCat(
          where, ".free is missing: say \"inside\" (a room) or \"outside\" (an obstacle)"));
    }
    const json& free = value["free"];
    if (free != "inside" && free != "outside") {
      return Invalid(absl::StrCat(where, ".free must be \"inside\" or \"outside\""));
    }
    loop.free_inside = free == "inside";
    if (value.contains("polygon")) {
      loop.shape = LoopShape::kPolygon;
      absl::StatusOr<std::vector<Vec2>> points = Points(value["polygon"], where + ".polygon");
      if (!points.ok()) return points.status();
      loop.vertices = *std::move(points);
    } else {
      loop.shape = LoopShape::kCircle;
      const json& circle = value["circle"];
      if (!circle.is_object())
        return Invalid(absl::StrCat(where, ".circle must be an object {center, radius}"));
      absl::Status ck = CheckKeys(circle, {"center", "radius"}, where + ".circle");
      if (!ck.ok()) return ck;
      if (!circle.contains("center"))
        return Invalid(absl::StrCat(where, ".circle.center is missing"));
      if (!circle.contains("radius"))
        return Invalid(absl::StrCat(where, ".circle.radius is missing"));
      absl::StatusOr<Vec2> center = Point(circle["center"], where + ".circle.center");
      if (!center.ok()) return center.status();
      absl::StatusOr<double> radius = Number(circle["radius"], where + ".circle.radius");
      if (!radius.ok()) return radius.status();
      loop.center = *center;
      loop.radius = *radius;
    }
  }
  absl::StatusOr<double> f = OptionalNumber(value, "friction", friction, where);
  if (!f.ok()) return f.status();
  absl::StatusOr<double> t = OptionalNumber(value, "theta_max_deg", theta_max_deg, where);
  if (!t.ok()) return t.status();
  loop.friction = *f;
  loop.theta_max_deg = *t;
  return loop;
}

json PointJson(const Vec2& p) { return json::array({p.x(), p.y()}); }

}  // namespace

absl::StatusOr<Surface> ParseSurfaceJson(std::string_view text) {
  if (text.size() > kMaxDocumentBytes) {
    return Invalid(absl::StrCat("surface document is ", text.size(), " bytes; at most ",
                                kMaxDocumentBytes, " are accepted"));
  }
  absl::StatusOr<json> parsed = ParseJsonText(text);
  if (!parsed.ok()) return Invalid(absl::StrCat("surface document is ", parsed.status().message()));
  json doc = *std::move(parsed);
  if (!doc.is_object()) return Invalid("surface document must be a JSON object");
  absl::Status keys = CheckKeys(doc, {"name", "loops", "friction", "theta_max_deg"}, "surface");
  if (!keys.ok()) return keys;
  if (!doc.contains("name")) return Invalid("name is missing");
  if (!doc["name"].is_string()) return Invalid("name must be a string");
  if (!doc.contains("loops")) return Invalid("loops is missing");
  if (!doc["loops"].is_array()) return Invalid("loops must be an array");

  absl::StatusOr<double> friction = OptionalNumber(doc, "friction", kDefaultFriction, "surface");
  if (!friction.ok()) return friction.status();
  absl::StatusOr<double> theta =
      OptionalNumber(doc, "theta_max_deg", kDefaultThetaMaxDeg, "surface");
  if (!theta.ok()) return theta.status();

  std::vector<Loop> loops;
  const json& loop_docs = doc["loops"];
  for (std::size_t i = 0; i < loop_docs.size(); ++i) {
    absl::StatusOr<Loop> loop = ParseLoop(loop_docs[i], static_cast<int>(i), *friction, *theta);
    if (!loop.ok()) return loop.status();
    loops.push_back(*std::move(loop));
  }
  return MakeSurface(doc["name"].get<std::string>(), std::move(loops));
}

std::string SurfaceToJson(const Surface& surface) {
  json loops = json::array();
  for (const Loop& loop : surface.loops()) {
    json out;
    switch (loop.shape) {
      case LoopShape::kPolygon:
      case LoopShape::kProfile: {
        json points = json::array();
        for (const Vec2& v : loop.vertices) points.push_back(PointJson(v));
        out[loop.shape == LoopShape::kPolygon ? "polygon" : "profile"] = std::move(points);
        break;
      }
      case LoopShape::kCircle:
        out["circle"] = {{"center", PointJson(loop.center)}, {"radius", loop.radius}};
        break;
    }
    out["free"] =
        loop.shape == LoopShape::kProfile ? "left" : (loop.free_inside ? "inside" : "outside");
    out["friction"] = loop.friction;
    out["theta_max_deg"] = loop.theta_max_deg;
    loops.push_back(std::move(out));
  }
  return json{{"name", surface.name()}, {"loops", std::move(loops)}}.dump();
}

}  // namespace foothold::geometry
