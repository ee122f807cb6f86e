#include "pictures.h"

#include <filesystem>
#include <iostream>
#include <map>

#include "client/render/kstep_figure.h"
#include "client/render/kstep_gravity_figure.h"
#include "client/render/kstep_player.h"
#include "client/render/recovery_figure.h"
#include "client/render/recovery_map_figure.h"
#include "client/render/recovery_player.h"
#include "client/render/surface_shape.h"
#include "output_file.h"

namespace foothold::cli {
namespace {

std::string Coord(double v) { return render::Num(v, 3); }

absl::StatusOr<render::SurfaceShape> FetchSurface(Context& ctx, const std::string& name) {
  absl::StatusOr<v1::Surface> surface = ctx.client->GetSurface(name);
  if (!surface.ok()) return surface.status();
  absl::StatusOr<render::SurfaceShape> shape = render::SurfaceShapeFromProto(*surface);
  if (!shape.ok()) {
    return absl::InternalError("surface '" + name + "' from the server cannot be drawn: " +
                               std::string(shape.status().message()));
  }
  return shape;
}

absl::StatusOr<render::KStepScene> KStepSceneOf(Context& ctx, const v1::MapRecord& record,
                                                const std::string& title) {
  absl::StatusOr<render::SurfaceShape> surface = FetchSurface(ctx, record.surface());
  if (!surface.ok()) return surface.status();
  const v1::Disc& goal = record.spec().has_kstep_gravity() ? record.spec().kstep_gravity().goal()
                                                           : record.spec().kstep().goal();
  return render::KStepScene{
      title, std::move(*surface), {goal.center().x(), goal.center().y()}, goal.radius()};
}

void Wrote(const Context& ctx, const std::string& what, const std::string& path,
           const std::string& detail) {
  if (!ctx.json) std::cout << "wrote " << what << " " << path << " (" << detail << ")\n";
}

// Both files are drawn before either is written, so a drawing error leaves neither.
absl::Status WriteBoth(const Context& ctx, const PictureFiles& files,
                       const absl::StatusOr<std::string>& svg, const std::string& svg_detail,
                       const absl::StatusOr<std::string>& html, const std::string& html_detail) {
  if (!files.svg.empty() && !svg.ok()) return svg.status();
  if (!files.html.empty() && !html.ok()) return html.status();
  if (!files.svg.empty()) {
    if (absl::Status s = WriteOutputFile("--svg", files.svg, *svg); !s.ok()) return s;
    Wrote(ctx, "SVG", files.svg, svg_detail);
  }
  if (!files.html.empty()) {
    if (absl::Status s = WriteOutputFile("--html", files.html, *html); !s.ok()) return s;
    Wrote(ctx, "HTML", files.html, html_detail);
  }
  return absl::OkStatus();
}

std::string StartName(const v1::RecoveryQuery& q) {
  return q.has_start_named() ? q.start_named() : "a given pose";
}

}  // namespace

absl::StatusOr<PictureFiles> PictureFilesFromFlags(const Args& args) {
  PictureFiles files;
  files.svg = args.Get("svg").value_or("");
  files.html = args.Get("html").value_or("");
  if (args.Has("svg")) {
    if (absl::Status s = CheckOutputFile("--svg", files.svg); !s.ok()) return s;
  }
  if (args.Has("html")) {
    if (absl::Status s = CheckOutputFile("--html", files.html); !s.ok()) return s;
  }
  if (!files.svg.empty() && !files.html.empty()) {
    // equivalent() sees files that exist (links, hard links); weakly_canonical() also catches
    // two spellings of one new file (./a.svg and a.svg, d/../a.svg).
    std::error_code ec, ec_svg, ec_html;
    const std::filesystem::path svg =
        std::filesystem::weakly_canonical(std::filesystem::absolute(files.svg), ec_svg);
    const std::filesystem::path html =
        std::filesystem::weakly_canonical(std::filesystem::absolute(files.html), ec_html);
    if (files.svg == files.html || std::filesystem::equivalent(files.svg, files.html, ec) ||
        (!ec_svg && !ec_html && svg == html)) {
      return absl::InvalidArgumentError("--svg and --html name the same file " + files.html);
    }
  }
  return files;
}

absl::Status WriteRecoveryPictures(Context& ctx, const PictureFiles& files, const std::string& map,
                                   const v1::RecoveryQuery& query, const v1::RecoveryPlan& plan) {
  if (!files.any()) return absl::OkStatus();
  absl::StatusOr<v1::MapRecord> record = ctx.client->GetMap(map);
  if (!record.ok()) return record.status();
  absl::StatusOr<v1::Robot> robot = ctx.client->GetRobot(record->spec().recovery().robot());
  if (!robot.ok()) return robot.status();
  absl::StatusOr<render::SurfaceShape> ground = FetchSurface(ctx, record->surface());
  if (!ground.ok()) return ground.status();
  std::string title = "map '" + map + "': " + robot->name() + " on " + record->surface() + ", " +
                      StartName(query) + " to " +
                      (query.has_goal_q() ? "a given pose" : "standing");
  std::map<std::string, double> masks(query.torque_limits().begin(), query.torque_limits().end());
  for (const auto& [joint, nm] : masks) title += ", " + joint + " " + render::Num(nm, 2) + " Nm";
  const render::RecoveryScene scene{
      title, std::move(*ground), {robot->joints().begin(), robot->joints().end()}};
  const std::vector<int> frames = render::KeyFrames(plan, 12);
  return WriteBoth(
      ctx, files,
      files.svg.empty() ? absl::StatusOr<std::string>("") : render::RecoveryStripSvg(scene, plan),
      std::to_string(frames.size()) + " of " + std::to_string(plan.waypoints_size()) +
          " waypoints drawn",
      files.html.empty() ? absl::StatusOr<std::string>("")
                         : render::RecoveryPlayerHtml(scene, plan),
      std::to_string(plan.waypoints_size()) + " waypoints animated");
}

namespace {

// The scene of a plan from `start` on a K-step map, titled with the start and `motion` ("along
// (dx, dy)", "at (vx, vy) m/s").
absl::StatusOr<render::KStepScene> KStepPlanScene(Context& ctx, const std::string& map,
                                                  Point2 start, const std::string& motion) {
  absl::StatusOr<v1::MapRecord> record = ctx.client->GetMap(map);
  if (!record.ok()) return record.status();
  return KStepSceneOf(ctx, *record,
                      "map '" + map + "' on " + record->surface() + ": from (" + Coord(start.x) +
                          ", " + Coord(start.y) + ") " + motion);
}

}  // namespace

absl::Status WriteKStepPlanPictures(Context& ctx, const PictureFiles& files, const std::string& map,
                                    Point2 start, Point2 direction, const v1::KStepPlan& plan) {
  if (!files.any()) return absl::OkStatus();
  absl::StatusOr<render::KStepScene> scene = KStepPlanScene(
      ctx, map, start, "along (" + Coord(direction.x) + ", " + Coord(direction.y) + ")");
  if (!scene.ok()) return scene.status();
  v1::KStepPlan drawn = plan;
  // An infeasible plan carries no points: draw the start and the direction anyway.
  if (drawn.points_size() == 0) {
    v1::Vec2* p = drawn.add_points();
    p->set_x(start.x);
    p->set_y(start.y);
  }
  const render::Point dir{direction.x, direction.y};
  const std::string detail =
      plan.feasible() ? std::to_string(plan.contacts()) + " contacts" : "infeasible";
  return WriteBoth(ctx, files, render::KStepPlanSvg(*scene, drawn, dir), detail,
                   render::KStepPlanHtml(*scene, drawn, dir), detail);
}

absl::Status WriteGravityPlanPictures(Context& ctx, const PictureFiles& files,
                                      const std::string& map, Point2 start, Point2 velocity,
                                      const v1::KStepGravityPlan& plan) {
  if (!files.any()) return absl::OkStatus();
  absl::StatusOr<render::KStepScene> scene = KStepPlanScene(
      ctx, map, start, "at (" + Coord(velocity.x) + ", " + Coord(velocity.y) + ") m/s");
  if (!scene.ok()) return scene.status();
  const render::Point s{start.x, start.y}, v{velocity.x, velocity.y};
  const std::string detail = plan.feasible()
                                 ? std::to_string(plan.contacts()) + " contacts, " +
                                       std::to_string(plan.flights_size()) + " parabolas"
                                 : "infeasible";
  return WriteBoth(ctx, files, render::GravityPlanSvg(*scene, plan, s, v), detail,
                   render::GravityPlanHtml(*scene, plan, s, v), detail);
}

int MapsRender(Context& ctx, const Args& args) {
  const std::string usage = "maps render NAME [--svg FILE] [--html FILE]";
  if (absl::Status s = Expect(args, 1, usage, {"svg", "html"}); !s.ok()) return UsageError(s);
  if (!args.Has("svg") && !args.Has("html")) {
    return UsageError(absl::InvalidArgumentError(
        "--svg FILE or --html FILE is required; usage: foothold " + usage));
  }
  absl::StatusOr<PictureFiles> files = PictureFilesFromFlags(args);
  if (!files.ok()) return ReportError(files.status());
  const std::string& name = args.positionals()[0];
  absl::StatusOr<v1::ExportMapResponse> exported = ctx.client->ExportMap(name);
  if (!exported.ok()) return ReportError(exported.status());
  absl::Status written;
  if (exported->has_kstep()) {
    absl::StatusOr<render::KStepScene> scene = KStepSceneOf(
        ctx, exported->map(), "map '" + name + "': k-step numbers on " + exported->map().surface());
    if (!scene.ok()) return ReportError(scene.status());
    const std::string detail = std::to_string(exported->kstep().points_size()) + " surface points";
    written = WriteBoth(ctx, *files, render::KStepMapSvg(*scene, exported->kstep()), detail,
                        render::KStepMapHtml(*scene, exported->kstep()), detail);
  } else if (exported->has_kstep_gravity()) {
    // Drawn as the first kind's map: a point's colour is its best departure's k over every
    // speed and arc.
    const v1::KStepGravityExport& g = exported->kstep_gravity();
    v1::KStepExport flat;
    flat.mutable_params()->set_ds(g.params().ds());
    if (g.params().has_theta_max_deg())
      flat.mutable_params()->set_theta_max_deg(g.params().theta_max_deg());
    *flat.mutable_params()->mutable_goal() = g.params().goal();
    *flat.mutable_points() = g.points();
    for (const v1::KStepGravityTrajectory& t : g.trajectories()) {
      v1::KStepTrajectory* out = flat.add_trajectories();
      out->set_from(t.from());
      out->set_to(t.to());
      if (t.has_k()) out->set_k(t.k());
    }
    absl::StatusOr<render::KStepScene> scene = KStepSceneOf(
        ctx, exported->map(),
        "map '" + name + "': k-step numbers on " + exported->map().surface() +
            " under gravity (best over " + std::to_string(g.speeds_size()) + " speeds)");
    if (!scene.ok()) return ReportError(scene.status());
    const std::string detail = std::to_string(g.points_size()) + " surface points";
    written = WriteBoth(ctx, *files, render::KStepMapSvg(*scene, flat), detail,
                        render::KStepMapHtml(*scene, flat), detail);
  } else if (exported->has_recovery()) {
    const std::string title = "recovery map '" + name + "': vertices and edges per contact state";
    const std::string detail = std::to_string(exported->recovery().states_size()) +
                               " contact states: vertices and edges; its poses stay in the "
                               "server, plans are drawn by plan --svg";
    written = WriteBoth(ctx, *files, render::RecoveryMapSvg(title, exported->recovery()), detail,
                        render::RecoveryMapHtml(title, exported->recovery()), detail);
  } else {
    return ReportError(
        absl::UnimplementedError("map '" + name + "' is of a kind this CLI cannot draw"));
  }
  if (!written.ok()) return ReportError(written);
  if (ctx.json) {
    nlohmann::json j = {{"map", name}};
    if (!files->svg.empty()) j["svg"] = files->svg;
    if (!files->html.empty()) j["html"] = files->html;
    PrintJson(j);
  }
  return kOk;
}

}  // namespace foothold::cli
