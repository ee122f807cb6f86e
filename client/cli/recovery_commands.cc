// foothold robots add/list, maps build --kind recovery, and plan on a recovery map.
#include <cstdint>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "pictures.h"
#include "recovery_output.h"
#include "recovery_query.h"
#include "simulation.h"
#include "text.h"
#include "text/quote.h"

namespace foothold::cli {
namespace {

constexpr std::size_t kMaxRobotBytes = 4 << 20;

absl::StatusOr<std::string> ReadTextFile(const std::string& what, const std::string& path) {
  return ReadInputFile(what + " ", path, kMaxRobotBytes);
}

}  // namespace

int RobotsAdd(Context& ctx, const Args& args) {
  const std::string usage = "robots add FILE.urdf --contacts FILE.json";
  if (absl::Status s = Expect(args, 1, usage, {"contacts"}); !s.ok()) return UsageError(s);
  if (std::string missing = Required(args, usage, {"contacts"}); !missing.empty()) {
    return UsageError(absl::InvalidArgumentError(missing));
  }
  absl::StatusOr<std::string> urdf = ReadTextFile("URDF", args.positionals()[0]);
  if (!urdf.ok()) return ReportError(urdf.status());
  absl::StatusOr<std::string> contacts = ReadTextFile("--contacts", *args.Get("contacts"));
  if (!contacts.ok()) return ReportError(contacts.status());
  absl::StatusOr<v1::AddRobotResponse> added = ctx.client->AddRobot(*urdf, *contacts);
  if (!added.ok()) return ReportError(added.status());
  if (ctx.json) {
    nlohmann::json j = RobotJson(added->robot());
    j["created"] = added->created();
    j["fallen_poses"] =
        std::vector<std::string>(added->fallen_poses().begin(), added->fallen_poses().end());
    j["missing_poses"] =
        std::vector<std::string>(added->missing_poses().begin(), added->missing_poses().end());
    j["can_stand"] = added->can_stand();
    if (!added->warning().empty()) j["warning"] = added->warning();
    PrintJson(j);
  } else {
    std::cout << (added->created() ? "registered" : "already registered") << " robot '"
              << added->robot().name() << "' (" << added->robot().joints_size() << " joints, "
              << added->robot().contacts_size() << " contacts, sha256 "
              << added->robot().content_hash().substr(0, 12) << ")\n";
    std::string poses;
    for (const std::string& p : added->fallen_poses()) poses += (poses.empty() ? "" : ", ") + p;
    std::cout << "fallen poses: " << (poses.empty() ? "none" : poses) << "\n";
    for (const std::string& p : added->missing_poses()) std::cout << "  no " << p << "\n";
    std::cout << (added->can_stand() ? "it can stand (with the default 0.02 m stability margin)\n"
                                     : "");
  }
  // A warning is for people, on stderr, whichever output was asked for; the robot is registered.
  if (!added->warning().empty()) std::cerr << "foothold: warning: " << added->warning() << "\n";
  return kOk;
}

int RobotsList(Context& ctx, const Args& args) {
  if (absl::Status s = Expect(args, 0, "robots list"); !s.ok()) return UsageError(s);
  absl::StatusOr<std::vector<v1::Robot>> robots = ctx.client->ListRobots();
  if (!robots.ok()) return ReportError(robots.status());
  if (ctx.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const v1::Robot& r : *robots) list.push_back(RobotJson(r));
    PrintJson({{"robots", list}});
  } else {
    std::cout << RobotTable(*robots);
  }
  return kOk;
}

int MapsBuildRecovery(Context& ctx, const Args& args) {
  const std::string usage =
      "maps build --kind recovery --robot NAME --surface NAME --name NAME [--step M] "
      "[--coarsest-step M] [--seed N] [--build-limit JOINT=NM ...] [--stability-margin M] "
      "[--detach]";
  if (absl::Status s = Expect(args, 0, usage,
                              {"kind", "robot", "surface", "name", "step", "coarsest-step", "seed",
                               "build-limit", "stability-margin", "detach"});
      !s.ok()) {
    return UsageError(s);
  }
  if (std::string missing = Required(args, usage, {"robot", "surface", "name"}); !missing.empty()) {
    return UsageError(absl::InvalidArgumentError(missing));
  }
  v1::BuildMapRequest request;
  request.set_name(*args.Get("name"));
  request.set_surface(*args.Get("surface"));
  v1::RecoveryParams* params = request.mutable_spec()->mutable_recovery();
  params->set_robot(*args.Get("robot"));
  if (args.Has("step")) {
    absl::StatusOr<double> step = ParseNumber("--step", *args.Get("step"));
    if (!step.ok()) return UsageError(step.status());
    params->set_lattice_step(*step);
  }
  if (args.Has("coarsest-step")) {
    absl::StatusOr<double> coarsest = ParseNumber("--coarsest-step", *args.Get("coarsest-step"));
    if (!coarsest.ok()) return UsageError(coarsest.status());
    params->set_coarsest_step(*coarsest);
  }
  if (args.Has("stability-margin")) {
    absl::StatusOr<double> margin =
        ParseNumber("--stability-margin", *args.Get("stability-margin"));
    if (!margin.ok()) return UsageError(margin.status());
    params->set_stability_margin(*margin);
  }
  if (args.Has("seed")) {
    absl::StatusOr<std::uint64_t> seed =
        ParseInteger<std::uint64_t>("--seed", *args.Get("seed"), 0, UINT64_MAX);
    if (!seed.ok()) return UsageError(seed.status());
    params->set_seed(*seed);
  }
  for (const std::string& b : args.GetAll("build-limit")) {
    const std::size_t eq = b.find('=');
    if (eq == std::string::npos || eq == 0) {
      return UsageError(
          absl::InvalidArgumentError("--build-limit must be JOINT=NM, got " + QuoteText(b)));
    }
    absl::StatusOr<double> nm =
        ParseNumber("--build-limit " + QuoteText(b.substr(0, eq)), b.substr(eq + 1));
    if (!nm.ok()) return UsageError(nm.status());
    (*params->mutable_build_limits())[b.substr(0, eq)] = *nm;
  }
  return RunBuild(ctx, args, request);
}

int PlanRecovery(Context& ctx, const Args& args) {
  const std::string usage =
      "plan --map NAME --start prone|supine|curled|FILE [--goal standing|FILE] "
      "[--torque-limit JOINT=NM ...] [--resolution M] [--upright-tolerance DEG] "
      "[--stability-margin M] [--settle-tolerance M] [--simulate] [--grow|--no-grow] [--json] "
      "[--svg FILE] [--html FILE]";
  if (absl::Status s = Expect(
          args, 0, usage,
          {"map", "start", "goal", "torque-limit", "resolution", "upright-tolerance",
           "stability-margin", "settle-tolerance", "simulate", "grow", "no-grow", "svg", "html"});
      !s.ok()) {
    return UsageError(s);
  }
  if (args.Has("grow") && args.Has("no-grow")) {
    return UsageError(absl::InvalidArgumentError("--grow and --no-grow: give one or neither"));
  }
  if (std::string missing = Required(args, usage, {"map", "start"}); !missing.empty()) {
    return UsageError(absl::InvalidArgumentError(missing));
  }
  if (args.Get("start")->find(',') != std::string::npos) {
    return UsageError(absl::InvalidArgumentError(
        "--direction is required for a kstep plan (--start X,Y --direction DX,DY); a recovery "
        "plan takes --start prone|supine|curled|FILE"));
  }
  v1::PlanRequest request;
  request.set_map(*args.Get("map"));
  RecoveryFlags flags;
  flags.start = *args.Get("start");
  flags.goal = args.Get("goal").value_or("standing");
  flags.torque_limits = args.GetAll("torque-limit");
  flags.resolution = args.Get("resolution");
  flags.upright_tolerance = args.Get("upright-tolerance");
  flags.stability_margin = args.Get("stability-margin");
  flags.settle_tolerance = args.Get("settle-tolerance");
  absl::Status parsed = RecoveryQueryFromFlags(flags, request.mutable_recovery());
  request.mutable_recovery()->set_simulate(args.Has("simulate"));
  if (args.Has("grow") || args.Has("no-grow"))
    request.mutable_recovery()->set_grow(args.Has("grow"));
  if (!parsed.ok()) return absl::IsNotFound(parsed) ? ReportError(parsed) : UsageError(parsed);
  absl::StatusOr<PictureFiles> pictures = PictureFilesFromFlags(args);
  if (!pictures.ok()) return ReportError(pictures.status());
  absl::StatusOr<v1::PlanResponse> plan = ctx.client->Plan(request);
  if (!plan.ok()) return ReportError(plan.status());
  if (!plan->has_recovery()) {
    return ReportError(
        absl::InvalidArgumentError("map '" + request.map() +
                                   "' answered with another plan kind; for a kstep map give "
                                   "--start X,Y --direction DX,DY"));
  }
  if (ctx.json) {
    nlohmann::json j = RecoveryPlanJson(plan->recovery());
    if (plan->recovery().has_simulation())
      j["simulation"] = SimulationJson(plan->recovery().simulation());
    PrintJson(j);
  } else {
    std::cout << RecoveryPlanText(plan->recovery());
    if (plan->recovery().has_simulation())
      std::cout << SimulationText(plan->recovery().simulation());
  }
  absl::Status drawn =
      WriteRecoveryPictures(ctx, *pictures, request.map(), request.recovery(), plan->recovery());
  if (!drawn.ok()) return ReportError(drawn);
  return kOk;
}

}  // namespace foothold::cli
