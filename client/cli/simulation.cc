#include "simulation.h"

#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "output.h"
#include "pictures.h"
#include "recovery_output.h"
#include "text.h"
#include "text/json_text.h"

namespace foothold::cli {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxPlanBytes = 64 << 20;

absl::Status Bad(const std::string& field, const std::string& what) {
  return absl::InvalidArgumentError(field + " " + what);
}

absl::StatusOr<double> Number(const json& j, const std::string& field) {
  if (!j.is_number()) return Bad(field, "must be a number");
  return j.get<double>();
}

absl::Status Vec(const json& j, const std::string& field, v1::Vec2* out) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    return Bad(field, "must be [x, z]");
  }
  out->set_x(j[0].get<double>());
  out->set_y(j[1].get<double>());
  return absl::OkStatus();
}

template <typename Map, typename Fill>
absl::Status NamedObject(const json& j, const std::string& field, Map* out, Fill fill) {
  if (!j.is_object()) return Bad(field, "must be an object keyed by name");
  for (const auto& [name, value] : j.items()) {
    if (absl::Status s = fill(value, field + "." + name.substr(0, 40), &(*out)[name]); !s.ok())
      return s;
  }
  return absl::OkStatus();
}

absl::Status WaypointFromJson(const json& w, const std::string& field, v1::RecoveryWaypoint* out) {
  if (!w.is_object()) return Bad(field, "must be an object");
  if (!w.contains("q") || !w["q"].is_array())
    return Bad(field + ".q", "must be an array of numbers");
  for (std::size_t i = 0; i < w["q"].size(); ++i) {
    absl::StatusOr<double> v = Number(w["q"][i], field + ".q[" + std::to_string(i) + "]");
    if (!v.ok()) return v.status();
    out->add_q(*v);
  }
  if (!w.contains("state") || !w["state"].is_string())
    return Bad(field + ".state", "must be a string");
  out->set_state(w["state"].get<std::string>());
  if (w.contains("contacts")) {
    if (!w["contacts"].is_array()) return Bad(field + ".contacts", "must be an array of names");
    for (const json& c : w["contacts"]) {
      if (!c.is_string()) return Bad(field + ".contacts", "must be an array of names");
      out->add_contacts(c.get<std::string>());
    }
  }
  auto number = [](const json& v, const std::string& f, double* d) {
    absl::StatusOr<double> n = Number(v, f);
    if (!n.ok()) return n.status();
    *d = *n;
    return absl::OkStatus();
  };
  if (absl::Status s =
          NamedObject(w.value("tau", json::object()), field + ".tau", out->mutable_tau(), number);
      !s.ok())
    return s;
  if (absl::Status s = NamedObject(w.value("forces", json::object()), field + ".forces",
                                   out->mutable_forces(), Vec);
      !s.ok())
    return s;
  if (absl::Status s = NamedObject(w.value("points", json::object()), field + ".points",
                                   out->mutable_points(), Vec);
      !s.ok())
    return s;
  if (w.contains("sliding") && w["sliding"].is_string())
    out->set_sliding(w["sliding"].get<std::string>());
  if (w.contains("margin") && w["margin"].is_number()) out->set_margin(w["margin"].get<double>());
  return absl::OkStatus();
}

json Deviation(const v1::SimulatedDeviation& d) {
  return {{"distance", Clean(d.distance())},
          {"point", d.point()},
          {"time", Clean(d.time())},
          {"waypoint", d.waypoint()}};
}

}  // namespace

absl::StatusOr<v1::RecoveryPlan> RecoveryPlanFromJson(const json& plan) {
  if (!plan.is_object()) return Bad("plan", "must be a JSON object (what plan --json writes)");
  v1::RecoveryPlan out;
  if (!plan.contains("feasible") || !plan["feasible"].is_boolean())
    return Bad("feasible", "must be true or false");
  out.set_feasible(plan["feasible"].get<bool>());
  if (!plan.contains("waypoints") || !plan["waypoints"].is_array())
    return Bad("waypoints", "must be an array");
  for (std::size_t i = 0; i < plan["waypoints"].size(); ++i) {
    absl::Status s = WaypointFromJson(plan["waypoints"][i], "waypoints[" + std::to_string(i) + "]",
                                      out.add_waypoints());
    if (!s.ok()) return s;
  }
  if (plan.contains("torque_limits")) {
    absl::Status s =
        NamedObject(plan["torque_limits"], "torque_limits", out.mutable_torque_limits(),
                    [](const json& v, const std::string& f, double* d) {
                      absl::StatusOr<double> n = Number(v, f);
                      if (!n.ok()) return n.status();
                      *d = *n;
                      return absl::OkStatus();
                    });
    if (!s.ok()) return s;
  }
  if (plan.contains("upright_tolerance_deg") && plan["upright_tolerance_deg"].is_number()) {
    out.set_upright_tolerance_deg(plan["upright_tolerance_deg"].get<double>());
  }
  return out;
}

json SimulationJson(const v1::Simulation& s) {
  json off = json::array();
  for (const v1::SimulatedContact& c : s.off_plan()) {
    off.push_back({{"kind", c.kind()},
                   {"name", c.name()},
                   {"start", Clean(c.start())},
                   {"end", Clean(c.end())},
                   {"waypoint", c.waypoint()}});
  }
  std::map<std::string, double> peaks(s.peak_torque().begin(), s.peak_torque().end());
  json peak = json::object();
  for (const auto& [joint, nm] : peaks) peak[joint] = Clean(nm);
  json times = json::array();
  for (double t : s.waypoint_times()) times.push_back(Clean(t));
  json samples = json::array();
  for (const v1::SimulatedSample& p : s.samples()) {
    json q = json::array(), planned = json::array();
    for (double v : p.q()) q.push_back(Clean(v));
    for (double v : p.planned_q()) planned.push_back(Clean(v));
    samples.push_back({{"time", Clean(p.time())}, {"q", q}, {"planned_q", planned}});
  }
  return {{"ends_standing", s.ends_standing()},
          {"stays_standing", s.stays_standing()},
          {"fell", s.fell()},
          {"worst_deviation", Deviation(s.worst())},
          {"worst_deviation_in_plan", Deviation(s.worst_in_plan())},
          {"peak_torque", peak},
          {"off_plan_contacts", off},
          {"waypoint_times", times},
          {"samples", samples},
          {"simulated_seconds", Clean(s.simulated_seconds())},
          {"cpu_seconds", Clean(s.cpu_seconds())},
          {"timestep", s.timestep()},
          {"summary", s.summary()}};
}

std::string SimulationText(const v1::Simulation& s) {
  std::ostringstream out;
  out << "in MuJoCo: " << s.summary() << "\n";
  std::map<std::string, double> peaks(s.peak_torque().begin(), s.peak_torque().end());
  out << "peak torque used per joint:";
  for (const auto& [joint, nm] : peaks) out << " " << joint << " " << Fmt("%.1f Nm", nm);
  out << "\n";
  for (const v1::SimulatedContact& c : s.off_plan()) {
    out << "  off plan: " << c.name() << " " << c.kind() << " at " << Fmt("%.2f s", c.start())
        << " (near waypoint " << c.waypoint() << ")\n";
  }
  return out.str();
}

int Simulate(Context& ctx, const Args& args) {
  const std::string usage = "simulate --map NAME --plan FILE.json [--svg FILE] [--html FILE]";
  if (absl::Status s = Expect(args, 0, usage, {"map", "plan", "svg", "html"}); !s.ok())
    return UsageError(s);
  if (std::string missing = Required(args, usage, {"map", "plan"}); !missing.empty()) {
    return UsageError(absl::InvalidArgumentError(missing));
  }
  const std::string path = *args.Get("plan");
  if (absl::Status readable = CheckInputFile(path); !readable.ok()) {
    return ReportError(absl::Status(readable.code(), "--plan: " + std::string(readable.message())));
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().size() > kMaxPlanBytes)
    return UsageError(absl::InvalidArgumentError("--plan " + path + " is larger than 64 MiB"));
  absl::StatusOr<json> doc = ParseJsonText(text.str());
  if (!doc.ok())
    return UsageError(absl::InvalidArgumentError("--plan: " + path + " is " +
                                                 std::string(doc.status().message())));
  absl::StatusOr<v1::RecoveryPlan> plan = RecoveryPlanFromJson(*doc);
  if (!plan.ok())
    return UsageError(
        absl::InvalidArgumentError("--plan " + path + ": " + std::string(plan.status().message())));
  absl::StatusOr<PictureFiles> pictures = PictureFilesFromFlags(args);
  if (!pictures.ok()) return ReportError(pictures.status());
  absl::StatusOr<v1::Simulation> simulation = ctx.client->Simulate(*args.Get("map"), *plan);
  if (!simulation.ok()) return ReportError(simulation.status());
  if (ctx.json) {
    PrintJson(SimulationJson(*simulation));
  } else {
    std::cout << SimulationText(*simulation);
  }
  *plan->mutable_simulation() = *simulation;
  absl::Status drawn =
      WriteRecoveryPictures(ctx, *pictures, *args.Get("map"), v1::RecoveryQuery(), *plan);
  if (!drawn.ok()) return ReportError(drawn);
  return kOk;
}

}  // namespace foothold::cli
