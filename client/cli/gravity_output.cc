#include "gravity_output.h"

#include <cmath>
#include <sstream>

#include "output.h"

namespace foothold::cli {
namespace {

using nlohmann::json;

json Pair(const v1::Vec2& v) { return json::array({Clean(v.x()), Clean(v.y())}); }

}  // namespace

json GravityParamsJson(const v1::KStepGravityParams& p) {
  return json{
      {"ds", p.ds()},
      {"theta_max_deg", p.has_theta_max_deg() ? json(p.theta_max_deg()) : json(nullptr)},
      {"goal",
       {{"center", {p.goal().center().x(), p.goal().center().y()}}, {"radius", p.goal().radius()}}},
      {"speed_bins", p.speed_bins()},
      {"speed_min", p.speed_min()},
      {"speed_max", p.speed_max()},
      {"dv_max", p.dv_max()},
      {"gravity", {p.gravity().x(), p.gravity().y()}}};
}

std::string GravitySpecSummary(const v1::KStepGravityParams& p) {
  std::ostringstream out;
  out << "kstep-gravity ds=" << p.ds() << " bins=" << p.speed_bins() << " speed=" << p.speed_min()
      << ".." << p.speed_max() << " dv_max=" << p.dv_max() << " gravity=(" << p.gravity().x() << ","
      << p.gravity().y() << ") theta_max="
      << (p.has_theta_max_deg() ? Fmt("%g", p.theta_max_deg()) + "deg" : std::string("per-loop"))
      << " goal=(" << p.goal().center().x() << "," << p.goal().center().y() << ")/"
      << p.goal().radius();
  return out.str();
}

json GravityExportJson(const std::string& name, const v1::KStepGravityExport& e) {
  json j = GravityParamsJson(e.params());
  j["kind"] = "kstep-gravity";
  j["name"] = name;
  j["speeds"] = json(std::vector<double>(e.speeds().begin(), e.speeds().end()));
  json points = json::array();
  for (const v1::KStepPoint& p : e.points()) {
    points.push_back(
        {{"x", Clean(p.x())}, {"y", Clean(p.y())}, {"nx", Clean(p.nx())}, {"ny", Clean(p.ny())}});
  }
  json trajectories = json::array();
  for (const v1::KStepGravityTrajectory& t : e.trajectories()) {
    trajectories.push_back({{"from", t.from()},
                            {"to", t.to()},
                            {"speed_bin", t.speed_bin()},
                            {"branch", t.branch()},
                            {"k", t.has_k() ? json(t.k()) : json(nullptr)},
                            {"velocity", Pair(t.launch_velocity())},
                            {"flight_time", Clean(t.flight_time())}});
  }
  j["points"] = std::move(points);
  j["trajectories"] = std::move(trajectories);
  return j;
}

json GravityPlanJson(const v1::KStepGravityPlan& p) {
  json j{{"feasible", p.feasible()}};
  if (!p.feasible()) {
    j["reason"] = p.reason();
    return j;
  }
  j["contacts"] = p.contacts();
  j["time"] = Clean(p.time());
  j["gravity"] = Pair(p.gravity());
  json flights = json::array(), contacts = json::array();
  for (int i = 0; i < p.flights_size(); ++i) {
    const v1::BallisticFlight& f = p.flights(i);
    flights.push_back({{"from", Pair(f.from())},
                       {"velocity", Pair(f.launch_velocity())},
                       {"duration", Clean(f.duration())},
                       {"to", Pair(f.to())},
                       {"arrival_velocity", Pair(f.arrival_velocity())}});
    if (i > 0) {
      contacts.push_back({{"point", Pair(f.from())},
                          {"velocity_before", Pair(p.flights(i - 1).arrival_velocity())},
                          {"velocity_after", Pair(f.launch_velocity())}});
    }
  }
  j["flights"] = std::move(flights);
  j["contacts_at"] = std::move(contacts);
  return j;
}

std::string GravityPlanText(const v1::KStepGravityPlan& p) {
  if (!p.feasible()) return "infeasible: " + p.reason() + "\n";
  std::ostringstream out;
  out << "feasible: " << p.contacts() << " contact" << (p.contacts() == 1 ? "" : "s")
      << ", flight time " << Fmt("%.3f s", p.time()) << "\n";
  for (int i = 0; i < p.flights_size(); ++i) {
    const v1::BallisticFlight& f = p.flights(i);
    const double speed = std::hypot(f.launch_velocity().x(), f.launch_velocity().y());
    out << "  " << (i == 0 ? "start   " : "contact ") << Fmt("(%8.3f, ", f.from().x())
        << Fmt("%8.3f)", f.from().y()) << "  leaves at " << Fmt("(%7.3f, ", f.launch_velocity().x())
        << Fmt("%7.3f) m/s", f.launch_velocity().y()) << Fmt(" (%.3f m/s)", speed)
        << Fmt(", flies %.3f s\n", f.duration());
  }
  const v1::Vec2& end = p.flights(p.flights_size() - 1).to();
  out << "  goal    " << Fmt("(%8.3f, ", end.x()) << Fmt("%8.3f)", end.y()) << "\n";
  return out.str();
}

}  // namespace foothold::cli
