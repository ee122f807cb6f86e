#include "commands.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "output.h"
#include "pictures.h"
#include "progress.h"
#include "text.h"
#include "text/quote.h"

namespace foothold::cli {
namespace {

// Common flags every command accepts (the dispatcher already handled them).
std::set<std::string> WithCommon(std::set<std::string> flags) {
  flags.insert({"server", "json", "timeout", "help", "token", "tls-ca", "load-balancing"});
  return flags;
}

}  // namespace

absl::Status Expect(const Args& args, std::size_t positionals, const std::string& usage,
                    std::set<std::string> flags) {
  absl::Status known = args.CheckKnown(WithCommon(std::move(flags)));
  if (!known.ok()) return known;
  if (args.positionals().size() != positionals) {
    return absl::InvalidArgumentError("usage: foothold " + usage);
  }
  return absl::OkStatus();
}

int UsageError(const absl::Status& status) {
  std::cerr << "foothold: " << BoundMessage(status.message()) << "\n";
  return kUsage;
}

std::string Required(const Args& args, const std::string& usage,
                     std::initializer_list<const char*> flags) {
  for (const char* f : flags) {
    if (!args.Has(f)) return std::string("--") + f + " is required; usage: foothold " + usage;
  }
  return "";
}

void PrintJson(const nlohmann::json& j) { std::cout << j.dump() << "\n"; }

namespace {

constexpr std::size_t kMaxSurfaceBytes = 4 << 20;

std::string Seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", s);
  return buf;
}

}  // namespace

int ReportError(const absl::Status& status) {
  std::cerr << "foothold: " << BoundMessage(status.message()) << " ("
            << absl::StatusCodeToString(status.code()) << ")\n";
  return kFailed;
}

int Health(Context& ctx, const Args& args) {
  if (absl::Status s = Expect(args, 0, "health"); !s.ok()) return UsageError(s);
  absl::Status status = ctx.client->Health();
  if (!status.ok()) return ReportError(status);
  if (ctx.json) {
    PrintJson({{"status", "SERVING"}, {"server", ctx.server}});
  } else {
    std::cout << "SERVING (" << ctx.server << ")\n";
  }
  return kOk;
}

int SurfacesAdd(Context& ctx, const Args& args) {
  if (absl::Status s = Expect(args, 1, "surfaces add FILE.json [--name NAME]", {"name"}); !s.ok()) {
    return UsageError(s);
  }
  absl::StatusOr<std::string> json = ReadInputFile("", args.positionals()[0], kMaxSurfaceBytes);
  if (!json.ok()) return ReportError(json.status());
  absl::StatusOr<v1::AddSurfaceResponse> added =
      ctx.client->AddSurface(*json, args.Get("name").value_or(""));
  if (!added.ok()) return ReportError(added.status());
  if (ctx.json) {
    nlohmann::json j = SurfaceJson(added->surface());
    j["created"] = added->created();
    PrintJson(j);
  } else {
    std::cout << (added->created() ? "registered" : "already registered") << " surface '"
              << added->surface().name() << "' (" << added->surface().num_loops()
              << " loops, sha256 " << added->surface().content_hash().substr(0, 12) << ")\n";
  }
  return kOk;
}

int SurfacesList(Context& ctx, const Args& args) {
  if (absl::Status s = Expect(args, 0, "surfaces list"); !s.ok()) return UsageError(s);
  absl::StatusOr<std::vector<v1::Surface>> surfaces = ctx.client->ListSurfaces();
  if (!surfaces.ok()) return ReportError(surfaces.status());
  if (ctx.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const v1::Surface& s : *surfaces) list.push_back(SurfaceJson(s));
    PrintJson({{"surfaces", list}});
  } else {
    std::cout << SurfaceTable(*surfaces);
  }
  return kOk;
}

int MapsBuild(Context& ctx, const Args& args) {
  const std::string kind = args.Get("kind").value_or("kstep");
  if (kind == "recovery") return MapsBuildRecovery(ctx, args);
  if (kind == "kstep-gravity") return MapsBuildGravity(ctx, args);
  const std::string usage =
      "maps build --kind kstep --surface NAME --ds DS [--theta-max DEG] --goal X,Y,R --name NAME "
      "[--detach]";
  if (absl::Status s =
          Expect(args, 0, usage, {"kind", "surface", "ds", "theta-max", "goal", "name", "detach"});
      !s.ok()) {
    return UsageError(s);
  }
  if (kind != "kstep") {
    return UsageError(absl::InvalidArgumentError(
        "--kind must be kstep, kstep-gravity or recovery, got " + QuoteText(kind)));
  }
  for (const char* required : {"surface", "goal", "name"}) {
    if (!args.Has(required)) {
      return UsageError(absl::InvalidArgumentError(std::string("--") + required +
                                                   " is required; usage: foothold " + usage));
    }
  }
  v1::BuildMapRequest request;
  request.set_name(*args.Get("name"));
  request.set_surface(*args.Get("surface"));
  v1::KStepParams* params = request.mutable_spec()->mutable_kstep();
  absl::StatusOr<double> ds = ParseNumber("--ds", args.Get("ds").value_or("0.25"));
  if (!ds.ok()) return UsageError(ds.status());
  params->set_ds(*ds);
  if (args.Has("theta-max")) {
    absl::StatusOr<double> theta = ParseNumber("--theta-max", *args.Get("theta-max"));
    if (!theta.ok()) return UsageError(theta.status());
    params->set_theta_max_deg(*theta);
  }
  absl::StatusOr<std::vector<double>> goal = ParseTuple("--goal", *args.Get("goal"), 3);
  if (!goal.ok()) return UsageError(goal.status());
  params->mutable_goal()->mutable_center()->set_x((*goal)[0]);
  params->mutable_goal()->mutable_center()->set_y((*goal)[1]);
  params->mutable_goal()->set_radius((*goal)[2]);
  return RunBuild(ctx, args, request);
}

int RunBuild(Context& ctx, const Args& args, const v1::BuildMapRequest& request) {
  absl::StatusOr<v1::BuildMapEvent> result;
  if (args.Has("detach")) {
    result = ctx.client->StartBuild(request);
  } else {
    ProgressBar bar(request.name());
    result =
        ctx.client->BuildMap(request, [&](const v1::BuildMapEvent& e) { bar.Update(e.map()); });
    bar.Done();
  }
  if (!result.ok()) return ReportError(result.status());
  if (ctx.json) {
    nlohmann::json j = MapRecordJson(result->map());
    j["existing"] = result->existing();
    PrintJson(j);
  } else if (result->existing()) {
    std::cout << "map '" << result->map().name() << "' with these parameters already exists ("
              << Seconds(result->map().build_seconds()) << " build); reusing it";
    // The store keys maps by their inputs, so a second name for the same map is not made.
    if (result->map().name() != request.name()) {
      std::cout << " — no map named '" << request.name() << "' was created; plan with --map "
                << result->map().name();
    }
    std::cout << "\n";
  } else if (args.Has("detach")) {
    std::cout << "build of map '" << result->map().name() << "' started (id " << result->map().id()
              << "); follow it with `foothold maps show " << result->map().name() << "`\n";
  } else {
    std::cout << "built map '" << result->map().name() << "' in "
              << Seconds(result->map().build_seconds()) << "\n"
              << MapDetails(result->map());
  }
  return kOk;
}

int MapsList(Context& ctx, const Args& args) {
  if (absl::Status s = Expect(args, 0, "maps list"); !s.ok()) return UsageError(s);
  absl::StatusOr<std::vector<v1::MapRecord>> maps = ctx.client->ListMaps();
  if (!maps.ok()) return ReportError(maps.status());
  if (ctx.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const v1::MapRecord& r : *maps) list.push_back(MapRecordJson(r));
    PrintJson({{"maps", list}});
  } else {
    std::cout << MapTable(*maps);
  }
  return kOk;
}

int MapsShow(Context& ctx, const Args& args) {
  if (absl::Status s = Expect(args, 1, "maps show NAME"); !s.ok()) return UsageError(s);
  absl::StatusOr<v1::MapRecord> map = ctx.client->GetMap(args.positionals()[0]);
  if (!map.ok()) return ReportError(map.status());
  if (ctx.json) {
    PrintJson(MapRecordJson(*map));
  } else {
    std::cout << MapDetails(*map);
  }
  return kOk;
}

int MapsDelete(Context& ctx, const Args& args) {
  if (absl::Status s = Expect(args, 1, "maps delete NAME"); !s.ok()) return UsageError(s);
  absl::Status deleted = ctx.client->DeleteMap(args.positionals()[0]);
  if (!deleted.ok()) return ReportError(deleted);
  if (ctx.json) {
    PrintJson({{"deleted", args.positionals()[0]}});
  } else {
    std::cout << "deleted map '" << args.positionals()[0] << "'\n";
  }
  return kOk;
}

int MapsCancel(Context& ctx, const Args& args) {
  if (absl::Status s = Expect(args, 1, "maps cancel NAME"); !s.ok()) return UsageError(s);
  absl::StatusOr<v1::MapRecord> map = ctx.client->CancelBuild(args.positionals()[0]);
  if (!map.ok()) return ReportError(map.status());
  if (ctx.json) {
    PrintJson(MapRecordJson(*map));
  } else {
    std::cout << "cancelling the build of map '" << map->name() << "'\n";
  }
  return kOk;
}

int MapsExport(Context& ctx, const Args& args) {
  if (args.Has("file")) return MapsExportFile(ctx, args);
  if (absl::Status s = Expect(args, 1, "maps export NAME --json"); !s.ok()) return UsageError(s);
  absl::StatusOr<v1::ExportMapResponse> exported = ctx.client->ExportMap(args.positionals()[0]);
  if (!exported.ok()) return ReportError(exported.status());
  // Export is data: JSON is the only format (compact, it can be large).
  std::cout << ExportJson(*exported).dump() << "\n";
  return kOk;
}

int Plan(Context& ctx, const Args& args) {
  if (args.Has("velocity")) return PlanGravity(ctx, args);
  if (!args.Has("direction")) return PlanRecovery(ctx, args);
  const std::string usage =
      "plan --map NAME --start X,Y --direction DX,DY [--json] [--svg FILE] [--html FILE]";
  if (absl::Status s = Expect(args, 0, usage, {"map", "start", "direction", "svg", "html"});
      !s.ok()) {
    return UsageError(s);
  }
  for (const char* required : {"map", "start", "direction"}) {
    if (!args.Has(required)) {
      return UsageError(absl::InvalidArgumentError(std::string("--") + required +
                                                   " is required; usage: foothold " + usage));
    }
  }
  absl::StatusOr<std::vector<double>> start = ParseTuple("--start", *args.Get("start"), 2);
  if (!start.ok()) return UsageError(start.status());
  absl::StatusOr<std::vector<double>> dir = ParseTuple("--direction", *args.Get("direction"), 2);
  if (!dir.ok()) return UsageError(dir.status());
  absl::StatusOr<PictureFiles> pictures = PictureFilesFromFlags(args);
  if (!pictures.ok()) return ReportError(pictures.status());
  absl::StatusOr<v1::KStepPlan> plan =
      ctx.client->PlanKStep(*args.Get("map"), {(*start)[0], (*start)[1]}, {(*dir)[0], (*dir)[1]});
  if (!plan.ok()) return ReportError(plan.status());
  if (ctx.json) {
    PrintJson(KStepPlanJson(*plan));
  } else {
    std::cout << KStepPlanText(*plan);
  }
  absl::Status drawn = WriteKStepPlanPictures(
      ctx, *pictures, *args.Get("map"), {(*start)[0], (*start)[1]}, {(*dir)[0], (*dir)[1]}, *plan);
  if (!drawn.ok()) return ReportError(drawn);
  return kOk;
}

}  // namespace foothold::cli
