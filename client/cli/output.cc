#include "output.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "foothold/client.h"
#include "gravity_output.h"
#include "recovery_output.h"

namespace foothold::cli {

double Clean(double x) {
  // 12 significant digits and nothing below a nanometre: far below any planner's resolution,
  // and free of the last-bit noise of trigonometry (8.000000000000641, -1.4e-15, -0.0).
  if (!std::isfinite(x)) return x;
  if (std::abs(x) < 1e-9) return 0.0;  // a nanometre: rounding noise around zero
  char text[32];
  std::snprintf(text, sizeof(text), "%.12g", x);
  const double r = std::strtod(text, nullptr);
  return r == 0.0 ? 0.0 : r;
}
std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

namespace {

using nlohmann::json;

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

json KStepParamsJson(const v1::KStepParams& p) {
  return json{{"ds", p.ds()},
              {"theta_max_deg", p.has_theta_max_deg() ? json(p.theta_max_deg()) : json(nullptr)},
              {"goal",
               {{"center", {p.goal().center().x(), p.goal().center().y()}},
                {"radius", p.goal().radius()}}}};
}

std::string Pad(const std::string& s, std::size_t w) {
  return s.size() >= w ? s + " " : s + std::string(w - s.size(), ' ');
}

}  // namespace

json SurfaceJson(const v1::Surface& s) {
  return json{{"name", s.name()},
              {"content_hash", s.content_hash()},
              {"num_loops", s.num_loops()},
              {"total_length", s.total_length()},
              {"created_unix_ms", s.created_unix_ms()}};
}

std::string SpecSummary(const v1::MapSpec& spec) {
  if (spec.has_kstep()) {
    const v1::KStepParams& p = spec.kstep();
    std::ostringstream out;
    out << "kstep ds=" << p.ds() << " theta_max="
        << (p.has_theta_max_deg() ? Fmt("%g", p.theta_max_deg()) + "deg" : std::string("per-loop"))
        << " goal=(" << p.goal().center().x() << "," << p.goal().center().y() << ")/"
        << p.goal().radius();
    return out.str();
  }
  if (spec.has_kstep_gravity()) return GravitySpecSummary(spec.kstep_gravity());
  if (spec.has_recovery()) {
    const v1::RecoveryParams& p = spec.recovery();
    std::ostringstream out;
    out << "recovery robot=" << p.robot() << " step=" << p.lattice_step() << " seed=" << p.seed()
        << " margin=" << p.stability_margin();
    return out.str();
  }
  return "unknown";
}

json MapRecordJson(const v1::MapRecord& r) {
  json j{{"name", r.name()},
         {"id", r.id()},
         {"state", Lower(MapStateName(r.state()))},
         {"surface", r.surface()},
         {"surface_hash", r.surface_hash()},
         {"progress", r.progress()},
         {"build_seconds", r.build_seconds()},
         {"blob_bytes", r.blob_bytes()},
         {"created_unix_ms", r.created_unix_ms()},
         {"ready_unix_ms", r.ready_unix_ms()},
         {"version", r.version()}};
  if (!r.error().empty()) j["error"] = r.error();
  if (r.versions_size() > 0) {
    json versions = json::array();
    for (const v1::MapVersion& v : r.versions()) {
      versions.push_back({{"version", v.version()},
                          {"origin", v.origin()},
                          {"note", v.note()},
                          {"blob_bytes", v.blob_bytes()},
                          {"blob_sha256", v.blob_sha256()},
                          {"vertices_added", v.vertices_added()},
                          {"edges_added", v.edges_added()},
                          {"created_unix_ms", v.created_unix_ms()}});
    }
    j["versions"] = std::move(versions);
  }
  if (r.spec().has_kstep()) {
    j["kind"] = "kstep";
    j["params"] = KStepParamsJson(r.spec().kstep());
  } else if (r.spec().has_kstep_gravity()) {
    j["kind"] = "kstep-gravity";
    j["params"] = GravityParamsJson(r.spec().kstep_gravity());
  } else if (r.spec().has_recovery()) {
    j["kind"] = "recovery";
    j["params"] = RecoveryParamsJson(r.spec().recovery());
  }
  if (r.has_recovery_stats()) j["stats"] = RecoveryStatsJson(r.recovery_stats());
  if (r.has_kstep_stats() || r.has_kstep_gravity_stats()) {
    const v1::KStepStats& s = r.has_kstep_stats() ? r.kstep_stats() : r.kstep_gravity_stats();
    j["stats"] = {{"num_points", s.num_points()},
                  {"num_trajectories", s.num_trajectories()},
                  {"num_unreachable", s.num_unreachable()},
                  {"k_max", s.k_max()}};
  }
  return j;
}

json ExportJson(const v1::ExportMapResponse& e) {
  if (e.has_recovery()) return RecoveryExportJson(e.map().name(), e.recovery());
  if (e.has_kstep_gravity()) return GravityExportJson(e.map().name(), e.kstep_gravity());
  json j;
  if (e.has_kstep()) {
    const v1::KStepExport& k = e.kstep();
    j["kind"] = "kstep";
    j["name"] = e.map().name();
    j["ds"] = k.params().ds();
    j["theta_max_deg"] =
        k.params().has_theta_max_deg() ? json(k.params().theta_max_deg()) : json(nullptr);
    j["goal"] = {{"center", {k.params().goal().center().x(), k.params().goal().center().y()}},
                 {"radius", k.params().goal().radius()}};
    json points = json::array();
    for (const v1::KStepPoint& p : k.points()) {
      points.push_back(
          {{"x", Clean(p.x())}, {"y", Clean(p.y())}, {"nx", Clean(p.nx())}, {"ny", Clean(p.ny())}});
    }
    json trajectories = json::array();
    for (const v1::KStepTrajectory& t : k.trajectories()) {
      trajectories.push_back(
          {{"from", t.from()}, {"to", t.to()}, {"k", t.has_k() ? json(t.k()) : json(nullptr)}});
    }
    j["points"] = std::move(points);
    j["trajectories"] = std::move(trajectories);
  }
  return j;
}

json KStepPlanJson(const v1::KStepPlan& p) {
  json j{{"feasible", p.feasible()}};
  if (p.feasible()) {
    j["contacts"] = p.contacts();
    j["length"] = Clean(p.length());
    json points = json::array();
    for (const v1::Vec2& v : p.points()) points.push_back({Clean(v.x()), Clean(v.y())});
    j["points"] = std::move(points);
  } else {
    j["reason"] = p.reason();
  }
  return j;
}

std::string SurfaceTable(const std::vector<v1::Surface>& surfaces) {
  if (surfaces.empty()) return "no surfaces registered\n";
  std::string out = Pad("NAME", 24) + Pad("LOOPS", 7) + Pad("LENGTH", 10) + "SHA256\n";
  for (const v1::Surface& s : surfaces) {
    out += Pad(s.name(), 24) + Pad(std::to_string(s.num_loops()), 7) +
           Pad(Fmt("%.2f", s.total_length()), 10) + s.content_hash().substr(0, 12) + "\n";
  }
  return out;
}

std::string MapTable(const std::vector<v1::MapRecord>& maps) {
  if (maps.empty()) return "no maps\n";
  std::string out =
      Pad("NAME", 24) + Pad("STATE", 11) + Pad("SURFACE", 18) + Pad("BUILD", 9) + "PARAMETERS\n";
  for (const v1::MapRecord& r : maps) {
    std::string state = Lower(MapStateName(r.state()));
    if (r.state() == v1::MAP_STATE_BUILDING) state += Fmt(" %.0f%%", 100 * r.progress());
    out += Pad(r.name(), 24) + Pad(state, 11) + Pad(r.surface(), 18) +
           Pad(r.state() == v1::MAP_STATE_READY ? Fmt("%.2fs", r.build_seconds()) : "-", 9) +
           SpecSummary(r.spec()) + "\n";
  }
  return out;
}

std::string MapDetails(const v1::MapRecord& r) {
  std::ostringstream out;
  out << "name:        " << r.name() << "\n"
      << "state:       " << Lower(MapStateName(r.state()));
  if (r.state() == v1::MAP_STATE_BUILDING) out << Fmt(" (%.0f%%)", 100 * r.progress());
  out << "\n"
      << "surface:     " << r.surface() << " (sha256 " << r.surface_hash().substr(0, 12) << ")\n"
      << "parameters:  " << SpecSummary(r.spec()) << "\n";
  if (r.state() == v1::MAP_STATE_READY) {
    out << "build:       " << Fmt("%.3f s", r.build_seconds()) << ", " << r.blob_bytes()
        << " bytes stored\n";
  }
  if (r.has_kstep_stats() || r.has_kstep_gravity_stats()) {
    const v1::KStepStats& s = r.has_kstep_stats() ? r.kstep_stats() : r.kstep_gravity_stats();
    out << "points:      " << s.num_points() << "\n"
        << "trajectories: " << s.num_trajectories() << " (" << s.num_unreachable()
        << " cannot reach the goal), k_max " << s.k_max() << "\n";
  }
  if (r.has_recovery_stats()) {
    const v1::RecoveryStats& s = r.recovery_stats();
    out << "vertices:    " << s.num_vertices() << " in " << s.num_states() << " contact states, "
        << s.num_edges() << " edges\n";
  }
  if (!r.error().empty()) out << "error:       " << r.error() << "\n";
  out << "id:          " << r.id() << "\n";
  if (r.versions_size() > 1) {
    out << "versions:\n";
    for (const v1::MapVersion& v : r.versions()) {
      out << "  " << v.version() << "  " << v.origin() << ", " << v.blob_bytes() << " bytes"
          << (v.blob_sha256().empty() ? "" : ", sha256 " + v.blob_sha256().substr(0, 12))
          << (v.note().empty() ? "" : ": " + v.note()) << "\n";
    }
  } else if (r.state() == v1::MAP_STATE_READY) {
    out << "version:     " << r.version() << "\n";
  }
  return out.str();
}

std::string KStepPlanText(const v1::KStepPlan& p) {
  if (!p.feasible()) return "infeasible: " + p.reason() + "\n";
  std::ostringstream out;
  out << "feasible: " << p.contacts() << " contact" << (p.contacts() == 1 ? "" : "s")
      << ", path length " << Fmt("%.3f", p.length()) << "\n";
  for (int i = 0; i < p.points_size(); ++i) {
    const char* label = i == 0 ? "start" : (i + 1 == p.points_size() ? "goal" : "contact");
    out << "  " << Pad(label, 8) << Fmt("(%8.3f, ", p.points(i).x())
        << Fmt("%8.3f)", p.points(i).y()) << "\n";
  }
  return out.str();
}

}  // namespace foothold::cli
