// foothold maps build --kind kstep-gravity ... and foothold plan ... --velocity VX,VY.
#include <cmath>
#include <iostream>

#include "args.h"
#include "commands.h"
#include "gravity_output.h"
#include "output.h"
#include "pictures.h"

namespace foothold::cli {
namespace {

std::string Missing(const Args& args, const std::string& usage,
                    std::initializer_list<const char*> required) {
  for (const char* flag : required) {
    if (!args.Has(flag)) return std::string("--") + flag + " is required; usage: foothold " + usage;
  }
  return "";
}

// The numbers of the build request, each named by its flag.
absl::Status FillParams(const Args& args, v1::KStepGravityParams* p) {
  absl::StatusOr<double> ds = ParseNumber("--ds", args.Get("ds").value_or("0.25"));
  if (!ds.ok()) return ds.status();
  p->set_ds(*ds);
  // Any whole number: footholdd checks its range (and says so naming speed_bins).
  absl::StatusOr<int> bins =
      ParseInteger("--speed-bins", *args.Get("speed-bins"), -1000000000, 1000000000);
  if (!bins.ok()) return bins.status();
  p->set_speed_bins(*bins);
  for (const auto& [flag, setter] :
       std::initializer_list<std::pair<const char*, void (v1::KStepGravityParams::*)(double)>>{
           {"speed-min", &v1::KStepGravityParams::set_speed_min},
           {"speed-max", &v1::KStepGravityParams::set_speed_max},
           {"dv-max", &v1::KStepGravityParams::set_dv_max}}) {
    absl::StatusOr<double> v = ParseNumber(std::string("--") + flag, *args.Get(flag));
    if (!v.ok()) return v.status();
    (p->*setter)(*v);
  }
  if (args.Has("theta-max")) {
    absl::StatusOr<double> theta = ParseNumber("--theta-max", *args.Get("theta-max"));
    if (!theta.ok()) return theta.status();
    p->set_theta_max_deg(*theta);
  }
  std::vector<double> g = {0.0, -9.81};
  if (args.Has("gravity")) {
    absl::StatusOr<std::vector<double>> parsed = ParseTuple("--gravity", *args.Get("gravity"), 2);
    if (!parsed.ok()) return parsed.status();
    g = *parsed;
  }
  p->mutable_gravity()->set_x(g[0]);
  p->mutable_gravity()->set_y(g[1]);
  absl::StatusOr<std::vector<double>> goal = ParseTuple("--goal", *args.Get("goal"), 3);
  if (!goal.ok()) return goal.status();
  p->mutable_goal()->mutable_center()->set_x((*goal)[0]);
  p->mutable_goal()->mutable_center()->set_y((*goal)[1]);
  p->mutable_goal()->set_radius((*goal)[2]);
  return absl::OkStatus();
}

}  // namespace

int MapsBuildGravity(Context& ctx, const Args& args) {
  const std::string usage =
      "maps build --kind kstep-gravity --surface NAME --ds DS --speed-bins N --speed-min V "
      "--speed-max V --dv-max V [--theta-max DEG] [--gravity GX,GY] --goal X,Y,R --name NAME "
      "[--detach]";
  if (absl::Status s = Expect(args, 0, usage,
                              {"kind", "surface", "ds", "speed-bins", "speed-min", "speed-max",
                               "dv-max", "theta-max", "gravity", "goal", "name", "detach"});
      !s.ok()) {
    return UsageError(s);
  }
  if (std::string missing =
          Missing(args, usage,
                  {"surface", "speed-bins", "speed-min", "speed-max", "dv-max", "goal", "name"});
      !missing.empty()) {
    return UsageError(absl::InvalidArgumentError(missing));
  }
  v1::BuildMapRequest request;
  request.set_name(*args.Get("name"));
  request.set_surface(*args.Get("surface"));
  if (absl::Status s = FillParams(args, request.mutable_spec()->mutable_kstep_gravity()); !s.ok()) {
    return UsageError(s);
  }
  return RunBuild(ctx, args, request);
}

int PlanGravity(Context& ctx, const Args& args) {
  const std::string usage =
      "plan --map NAME --start X,Y --velocity VX,VY [--json] [--svg FILE] [--html FILE]";
  if (absl::Status s = Expect(args, 0, usage, {"map", "start", "velocity", "svg", "html"});
      !s.ok()) {
    return UsageError(s);
  }
  if (std::string missing = Missing(args, usage, {"map", "start", "velocity"}); !missing.empty()) {
    return UsageError(absl::InvalidArgumentError(missing));
  }
  absl::StatusOr<std::vector<double>> start = ParseTuple("--start", *args.Get("start"), 2);
  if (!start.ok()) return UsageError(start.status());
  absl::StatusOr<std::vector<double>> v = ParseTuple("--velocity", *args.Get("velocity"), 2);
  if (!v.ok()) return UsageError(v.status());
  absl::StatusOr<PictureFiles> pictures = PictureFilesFromFlags(args);
  if (!pictures.ok()) return ReportError(pictures.status());
  v1::PlanRequest request;
  request.set_map(*args.Get("map"));
  v1::KStepGravityQuery* q = request.mutable_kstep_gravity();
  q->mutable_start()->set_x((*start)[0]);
  q->mutable_start()->set_y((*start)[1]);
  q->mutable_velocity()->set_x((*v)[0]);
  q->mutable_velocity()->set_y((*v)[1]);
  absl::StatusOr<v1::PlanResponse> response = ctx.client->Plan(request);
  if (!response.ok()) return ReportError(response.status());
  if (!response->has_kstep_gravity()) {
    return ReportError(
        absl::InvalidArgumentError("map '" + request.map() +
                                   "' is not a kstep-gravity map: --velocity plans only on those "
                                   "(use --direction for a kstep map)"));
  }
  const v1::KStepGravityPlan& plan = response->kstep_gravity();
  if (ctx.json) {
    PrintJson(GravityPlanJson(plan));
  } else {
    std::cout << GravityPlanText(plan);
  }
  absl::Status drawn = WriteGravityPlanPictures(
      ctx, *pictures, request.map(), {(*start)[0], (*start)[1]}, {(*v)[0], (*v)[1]}, plan);
  if (!drawn.ok()) return ReportError(drawn);
  return kOk;
}

}  // namespace foothold::cli
