#include "recovery_output.h"

#include <cstdio>
#include <map>
#include <sstream>

#include "client/render/recovery_failure.h"
#include "output.h"

namespace foothold::cli {
namespace {

using nlohmann::json;

// Proto maps have no order; the output is sorted by name.
template <typename V, typename F>
json NamedMap(const google::protobuf::Map<std::string, V>& m, const F& value) {
  std::map<std::string, json> sorted;
  for (const auto& [k, v] : m) sorted[k] = value(v);
  json j = json::object();
  for (auto& [k, v] : sorted) j[k] = std::move(v);
  return j;
}

json Xz(const v1::Vec2& v) { return json::array({Clean(v.x()), Clean(v.y())}); }

}  // namespace

json RobotJson(const v1::Robot& r) {
  json limits = json::object();
  for (int j = 0; j < r.joints_size() && j < r.torque_limits_size(); ++j) {
    limits[r.joints(j)] = r.torque_limits(j);
  }
  return json{
      {"name", r.name()},
      {"content_hash", r.content_hash()},
      {"joints", json(std::vector<std::string>(r.joints().begin(), r.joints().end()))},
      {"torque_limits", limits},
      {"contacts", json(std::vector<std::string>(r.contacts().begin(), r.contacts().end()))},
      {"created_unix_ms", r.created_unix_ms()}};
}

std::string RobotTable(const std::vector<v1::Robot>& robots) {
  if (robots.empty()) return "no robots registered\n";
  std::ostringstream out;
  out << "NAME                    JOINTS CONTACTS SHA256\n";
  for (const v1::Robot& r : robots) {
    std::string name = r.name();
    name.resize(std::max<std::size_t>(name.size() + 1, 24), ' ');
    std::string joints = std::to_string(r.joints_size());
    joints.resize(7, ' ');
    std::string contacts = std::to_string(r.contacts_size());
    contacts.resize(9, ' ');
    out << name << joints << contacts << r.content_hash().substr(0, 12) << "\n";
  }
  return out.str();
}

json RecoveryParamsJson(const v1::RecoveryParams& p) {
  return json{{"robot", p.robot()},
              {"lattice_step", p.lattice_step()},
              {"build_limits", NamedMap(p.build_limits(), [](double v) { return json(v); })},
              {"seed", p.seed()},
              {"stability_margin", p.stability_margin()},
              {"coarsest_step", p.coarsest_step()}};
}

json RecoveryStatsJson(const v1::RecoveryStats& s) {
  return json{{"num_vertices", s.num_vertices()},
              {"num_edges", s.num_edges()},
              {"num_states", s.num_states()},
              {"lattice_step", s.lattice_step()},
              {"build_limits", NamedMap(s.build_limits(), [](double v) { return json(v); })},
              {"stability_margin", s.stability_margin()},
              {"coarsest_step", s.coarsest_step()}};
}

json RecoveryExportJson(const std::string& name, const v1::RecoveryExport& e) {
  json states = json::array();
  for (const v1::RecoveryStateSummary& s : e.states()) {
    states.push_back({{"state", s.state()}, {"vertices", s.vertices()}, {"edges", s.edges()}});
  }
  return json{
      {"kind", "recovery"},
      {"name", name},
      {"robot", e.robot()},
      {"surface", e.surface()},
      {"lattice_step", e.lattice_step()},
      {"seed", e.seed()},
      {"build_limits", NamedMap(e.build_limits(), [](double v) { return json(v); })},
      {"resolution", e.resolution()},
      {"translation_invariant", e.translation_invariant()},
      {"stability_margin", e.stability_margin()},
      {"coarsest_step", e.coarsest_step()},
      {"num_vertices", e.num_vertices()},
      {"num_edges", e.num_edges()},
      {"states", std::move(states)},
      {"coverage",
       {{"positions",
         json(std::vector<double>(e.lattice_positions().begin(), e.lattice_positions().end()))},
        {"contacts", json(std::vector<int>(e.contacts_at().begin(), e.contacts_at().end()))}}}};
}

json SettleJson(const v1::Settle& s) {
  return json{{"state", s.state()},
              {"max_move", Clean(s.max_move())},
              {"moved", NamedMap(s.moved(), [](double v) { return json(Clean(v)); })}};
}

json RecoveryPlanJson(const v1::RecoveryPlan& p) {
  json j{{"feasible", p.feasible()},
         {"stability_margin", p.stability_margin()},
         {"upright_tolerance_deg", Clean(p.upright_tolerance_deg())},
         {"contact_changes", p.contact_changes()},
         {"states", json(std::vector<std::string>(p.states().begin(), p.states().end()))},
         {"length", Clean(p.length())},
         {"peak_ratio", NamedMap(p.peak_ratio(), [](double v) { return json(Clean(v)); })},
         {"torque_limits", NamedMap(p.torque_limits(), [](double v) { return json(v); })}};
  if (!p.feasible()) {
    j["failure"] = render::RecoveryFailureName(p.failure_kind());
    j["reason"] = p.reason();
  } else {
    j["min_margin"] = Clean(p.min_margin());
  }
  j["map_version"] = p.map_version();
  if (p.has_growth()) {
    const v1::MapGrowth& g = p.growth();
    j["growth"] = {{"tried", g.tried()},
                   {"grew", g.grew()},
                   {"stored", g.stored()},
                   {"state", g.state()},
                   {"vertices_added", g.vertices_added()},
                   {"edges_added", g.edges_added()},
                   {"reason", g.reason()}};
  }
  if (p.has_start_settle()) j["start_settle"] = SettleJson(p.start_settle());
  if (p.has_goal_settle()) j["goal_settle"] = SettleJson(p.goal_settle());
  json waypoints = json::array();
  for (const v1::RecoveryWaypoint& w : p.waypoints()) {
    json q = json::array();
    for (double v : w.q()) q.push_back(Clean(v));
    waypoints.push_back(
        {{"q", q},
         {"state", w.state()},
         {"contacts", json(std::vector<std::string>(w.contacts().begin(), w.contacts().end()))},
         {"points", NamedMap(w.points(), Xz)},
         {"tau", NamedMap(w.tau(), [](double v) { return json(Clean(v)); })},
         {"forces", NamedMap(w.forces(), Xz)},
         {"torque_ratio", Clean(w.torque_ratio())},
         {"margin", Clean(w.margin())},
         {"sliding", w.sliding()}});
  }
  j["waypoints"] = std::move(waypoints);
  return j;
}

namespace {

// One line on what the query did to grow its map, when it could have.
std::string GrowthText(const v1::RecoveryPlan& p) {
  if (!p.has_growth()) return "";
  const v1::MapGrowth& g = p.growth();
  if (g.grew()) {
    return "map grown in " + g.state() + ": +" + std::to_string(g.vertices_added()) +
           " vertices, +" + std::to_string(g.edges_added()) + " edges" +
           (g.stored() ? ", stored as version " + std::to_string(p.map_version())
                       : " (not stored: " + g.reason() + ")") +
           "\n";
  }
  return "map not grown: " + g.reason() + "\n";
}

}  // namespace

std::string RecoveryPlanText(const v1::RecoveryPlan& p) {
  std::ostringstream out;
  out << GrowthText(p);
  if (!p.feasible()) {
    out << "infeasible (" << render::RecoveryFailureName(p.failure_kind()) << "): " << p.reason()
        << "\n";
    return out.str();
  }
  out << "feasible: " << p.contact_changes() << " contact change"
      << (p.contact_changes() == 1 ? "" : "s") << ", length " << Fmt("%.3f m", p.length()) << ", "
      << p.waypoints_size() << " waypoints\n";
  out << "stability margin " << Fmt("%.3f m", p.stability_margin())
      << " (every waypoint keeps at least " << Fmt("%.3f m", p.min_margin()) << ")\n";
  if (p.start_settle().max_move() > 0.0) {
    out << "start settled onto the ground: points moved up to "
        << Fmt("%.4f m", p.start_settle().max_move()) << ", resting on " << p.start_settle().state()
        << "\n";
  }
  out << "states:\n";
  for (const std::string& s : p.states()) out << "  " << s << "\n";
  out << "peak torque ratio per joint (limit):\n";
  std::map<std::string, double> peaks(p.peak_ratio().begin(), p.peak_ratio().end());
  for (const auto& [joint, ratio] : peaks) {
    auto limit = p.torque_limits().find(joint);
    out << "  " << joint << " " << Fmt("%.3f", ratio);
    if (limit != p.torque_limits().end()) out << " (" << Fmt("%g Nm", limit->second) << ")";
    out << "\n";
  }
  return out.str();
}

}  // namespace foothold::cli
