// The thesis's recovery experiments (4.4), reproduced on one map per ground:
//   recovery_experiments [--ground flat] [--step 0.2] [--margin M] [--robot NAME] ...
// (--help lists every flag). For every named fallen pose: a plan at the build limits (100 Nm),
// the lowest uniform limit at which the map plans (the frontier) with the pose that needs it,
// that limit with the elbow at a quarter of it (from the same map, by masking), and the answer
// just below the frontier. Each line gives the contact-state sequence, the peak torque ratio
// per joint, the plan length and the query time. Not a test: docs/recovery.md quotes the
// numbers; tests/pim/recovery_test.cc asserts their shape.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "core/pim/internal/build_estimate.h"
#include "core/pim/internal/builder.h"
#include "core/pim/internal/frontier.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/query.h"
#include "core/pim/internal/recovery_map_data.h"
#include "core/pim/internal/standing.h"
#include "core/pim/recovery_map.h"
#include "core/statics/margin.h"
#include "sim/replay.h"
#include "tools/recovery/limit_cases.h"
#include "tools/recovery/map_cut.h"
#include "tools/recovery/perturbed_starts.h"
#include "tools/recovery/tool_inputs.h"

using namespace foothold;
using namespace foothold::pim;

namespace {

void Print(const std::string& label, const robot::RobotModel& model, const RecoveryPlan& plan,
           double ms) {
  std::cout << "  " << std::left << std::setw(34) << label << std::right;
  if (!plan.feasible) {
    std::cout << "infeasible in " << std::setprecision(3) << ms << " ms: " << plan.reason << "\n";
    return;
  }
  std::cout << "plan in " << std::setprecision(3) << ms << " ms, " << plan.contact_changes
            << " contact changes, length " << std::setprecision(3) << plan.length << " m, "
            << plan.waypoints.size() << " waypoints; peak ratio";
  for (int j = 0; j < plan.peak_ratio.size(); ++j) {
    std::cout << " " << model.joints()[j].name << " " << std::setprecision(2) << plan.peak_ratio[j];
  }
  // The joint range the plan uses, to compare with the model's (see --joint-range).
  std::cout << "\n    joints used (deg):";
  for (int j = 0; j < model.num_joints(); ++j) {
    double lo = INFINITY, hi = -INFINITY;
    for (const Waypoint& w : plan.waypoints) {
      lo = std::min(lo, w.q[robot::kBaseDofs + j]);
      hi = std::max(hi, w.q[robot::kBaseDofs + j]);
    }
    std::cout << " " << model.joints()[j].name << " " << std::setprecision(3)
              << lo * 180 / std::numbers::pi << ".." << hi * 180 / std::numbers::pi;
  }
  // Where the plan is closest to tipping: its smallest margin (m), overall and before the
  // final contact state (standing), to compare across margins.
  auto tightest = [&](bool before_end) {
    std::optional<std::size_t> at;
    for (std::size_t i = 0; i < plan.waypoints.size(); ++i) {
      if (before_end && plan.waypoints[i].state == plan.waypoints.back().state) continue;
      if (!at || plan.waypoints[i].margin < plan.waypoints[*at].margin) at = i;
    }
    if (!at) return std::string("-");
    std::ostringstream out;
    out << std::setprecision(3) << plan.waypoints[*at].margin << " m at waypoint " << *at << " ["
        << StateName(plan.waypoints[*at].state, model.contact_names()) << "]";
    return out.str();
  };
  std::cout << "\n    smallest margin " << tightest(false) << "; before standing "
            << tightest(true);
  std::cout << "\n    states:";
  for (ContactState s : plan.states)
    std::cout << " [" << StateName(s, model.contact_names()) << "]";
  std::cout << "\n";
}

struct Flags {
  tools::ToolInputs inputs;
  double step = 0.2;
  double coarsest_step = 0.0;  // m: > 0, an adaptive lattice (arc_lattice.h)
  int per_sample = RecoveryBuildParams{}.select.per_sample;
  double margin = statics::kDefaultMargin;
  std::string cache;       // load the map from here if it is there, else build it and save it here
  double tilt_deg = -1.0;  // < 0: the standing goal's own upright tolerance
  int steer_candidates = QueryParams{}.steer_candidates;
  int perturbed = 0;           // success rate over this many perturbed starts
  std::string pose = "prone";  // the named pose they are perturbed from
  bool grow = false;           // and grow the map for those whose start does not plan
  double cut = 0.0;  // m: > 0, grow each start on the map with a hole of this radius around it
  RecoveryGrowParams growth;  // how far one growth reaches
  bool skip_named = false;
  double amplitude = 0.6;  // rad: joint perturbation of the perturbed starts
  double at = 0.5;         // where along the ground they lie (fraction of its length)
  bool verbose = false;
  bool replay = false;  // replay the named poses' plans in MuJoCo
  int settle = 0;       // starts per fallen pose as a state estimator reports them
  double settle_deg = 3.0;
};

QueryParams BaseQuery(const Flags& flags) {
  QueryParams q;
  q.steer_candidates = flags.steer_candidates;
  return q;
}

Roadmap BuildOrLoad(const Flags& flags, const robot::RobotModel& model,
                    const geometry::Surface& ground) {
  RecoveryBuildParams params;
  params.sampling.step = flags.step;
  params.sampling.coarsest_step = flags.coarsest_step;
  params.select.per_sample = flags.per_sample;
  params.stability_margin = flags.margin;
  params.threads = 2;
  const auto t0 = std::chrono::steady_clock::now();
  absl::StatusOr<Roadmap> map = absl::NotFoundError("no cache");
  if (!flags.cache.empty()) {
    std::ifstream in(flags.cache, std::ios::binary);
    if (in) map = Roadmap::Deserialize(std::string(std::istreambuf_iterator<char>(in), {}));
  }
  if (!map.ok()) {
    map = BuildRoadmap(model, ground, params);
    if (map.ok() && !flags.cache.empty()) {
      std::ofstream(flags.cache, std::ios::binary) << map->Serialize();
    }
  }
  Roadmap built = tools::OrExit(std::move(map), "map");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Samples over every contact state: what coverage per sample is measured against.
  const BuildEstimate counted = EstimateBuild(model, ground, params);
  std::cout << flags.inputs.ground << ", step " << flags.step;
  if (built.info().coarsest_step > 0.0)
    std::cout << " (adaptive to " << built.info().coarsest_step << ")";
  std::cout << ", margin " << built.info().stability_margin << " m: " << counted.samples
            << " samples, " << built.vertices().size() << " vertices, " << built.edges().size()
            << " edges, built in " << seconds << " s\n";
  return built;
}

// The perturbed starts the flags ask for: around prone (at --at along the ground) or around
// another named pose where it lies.
std::vector<Eigen::VectorXd> PerturbedStarts(const Flags& flags, const robot::RobotModel& model,
                                             const geometry::Surface& ground) {
  const Eigen::VectorXd pose = tools::OrExit(NamedPose(model, ground, flags.pose), flags.pose);
  if (flags.pose == "prone") {
    return PerturbedProneStarts(model, ground, pose, flags.perturbed, 2026, 2000, flags.amplitude,
                                flags.at);
  }
  return PerturbedStartsAround(model, ground, pose, flags.perturbed, 2026, 2000, flags.amplitude);
}

// The share of perturbed starts that plan at the build limits.
void SuccessRate(const Flags& flags, const robot::RobotModel& model,
                 const geometry::Surface& ground, const RecoveryPlanner& planner,
                 const StandingGoal& standing, const Eigen::VectorXd& build) {
  const std::vector<Eigen::VectorXd> starts = PerturbedStarts(flags, model, ground);
  int planned = 0, not_steerable = 0;
  for (const Eigen::VectorXd& start : starts) {
    QueryParams q = BaseQuery(flags);
    q.limits = build;
    const auto t = std::chrono::steady_clock::now();
    absl::StatusOr<RecoveryPlan> plan = planner.Plan(start, std::nullopt, standing, q);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    if (plan.ok() && plan->feasible) ++planned;
    if (plan.ok() && plan->failure == Failure::kStart) {
      ++not_steerable;
      if (flags.verbose)
        std::cout << "  not steerable in " << ms << " ms: " << plan->reason << "\n";
    }
  }
  std::cout << "perturbed " << flags.pose << " starts: " << planned << " of " << starts.size()
            << " planned, " << not_steerable << " not steerable\n";
}

// What a growing query did, for --verbose.
std::string Said(const RecoveryGrowth& growth) {
  return growth.grew ? "grew +" + std::to_string(growth.vertices_added) + " vertices"
                     : growth.reason;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double Slowest(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

// The perturbed starts again, each query growing the map where its start failed
// (RecoveryMap::PlanGrowing), in order, as a daemon with --grow would: the
// share that plans before and after growth, the growing queries' times, the vertices added.
void GrowingStarts(const Flags& flags, const robot::RobotModel& model,
                   const geometry::Surface& ground, const Roadmap& built) {
  const std::vector<Eigen::VectorXd> starts = PerturbedStarts(flags, model, ground);
  RecoveryMap map = internal::RecoveryMapData::Wrap(built, model, ground);
  const int vertices_before = map.num_vertices();
  int planned = 0, tried = 0, grew = 0;
  std::vector<double> growing_ms;
  for (const Eigen::VectorXd& start : starts) {
    RecoveryQuery query;
    query.start = start;
    const auto t = std::chrono::steady_clock::now();
    absl::StatusOr<RecoveryMap::GrownAnswer> a = map.PlanGrowing(query, flags.growth);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    if (!a.ok()) {
      std::cout << "  error: " << a.status() << "\n";
      continue;
    }
    if (a->answer.plan.feasible) ++planned;
    if (!a->growth.tried) continue;
    ++tried;
    growing_ms.push_back(ms);
    if (a->growth.grew) {
      ++grew;
      map = *a->map;
    }
    if (flags.verbose) std::cout << "  growing query, " << ms << " ms: " << Said(a->growth) << "\n";
  }
  std::cout << "with growth: " << planned << " of " << starts.size() << " planned; " << tried
            << " queries grew the map, " << grew << " of them kept (+"
            << map.num_vertices() - vertices_before << " vertices), growing queries' median "
            << Median(growing_ms) << " ms, slowest " << Slowest(growing_ms) << " ms\n";
}

// Each perturbed start on the map with a hole around it (map_cut.h: its own state and the
// states one contact smaller, their contacts within --cut of the start's), so that no vertex
// reaches it, then the same query growing that cut map: the share growth answers, its time and
// what it added. Each start gets its own cut of the built map.
void CutStarts(const Flags& flags, const robot::RobotModel& model, const geometry::Surface& ground,
               const Roadmap& built) {
  const std::vector<Eigen::VectorXd> starts = PerturbedStarts(flags, model, ground);
  const PoseChecker touching(model, ground, built.info().build_limits, 0.0);
  int planned_cut = 0, not_steerable = 0, planned_grown = 0;
  std::vector<double> growing_ms, added;
  for (const Eigen::VectorXd& start : starts) {
    const RecoveryMap map = internal::RecoveryMapData::Wrap(
        tools::OrExit(
            WithoutVerticesNear(built, touching, start, touching.Touching(start), flags.cut),
            "--cut"),
        model, ground);
    RecoveryQuery query;
    query.start = start;
    absl::StatusOr<RecoveryAnswer> before = map.Plan(query);
    if (!before.ok()) {
      std::cout << "  error: " << before.status() << "\n";
      continue;
    }
    planned_cut += before->plan.feasible;
    not_steerable += before->plan.failure == Failure::kStart;
    const auto t = std::chrono::steady_clock::now();
    absl::StatusOr<RecoveryMap::GrownAnswer> a = map.GrowAfter(query, *before, flags.growth);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    if (!a.ok()) {
      std::cout << "  error: " << a.status() << "\n";
      continue;
    }
    planned_grown += a->answer.plan.feasible;
    if (!a->growth.tried) continue;
    growing_ms.push_back(ms);
    added.push_back(a->growth.vertices_added);
    if (flags.verbose) std::cout << "  growing query, " << ms << " ms: " << Said(a->growth) << "\n";
  }
  std::cout << "with a hole of " << flags.cut << " m around each start: " << planned_cut << " of "
            << starts.size() << " plan (" << not_steerable
            << " not steerable); growing: " << planned_grown << " of " << starts.size() << " plan; "
            << growing_ms.size() << " growing queries, median " << Median(growing_ms)
            << " ms, slowest " << Slowest(growing_ms) << " ms, median +" << Median(added)
            << " vertices\n";
}

// Starts per fallen pose as a state estimator reports them (height off by up to 1 cm, every
// joint by up to --settle-deg), at three settle tolerances.
void EstimatorStarts(const Flags& flags, const robot::RobotModel& model,
                     const geometry::Surface& ground, const RecoveryPlanner& planner,
                     const StandingGoal& standing) {
  const double deg = flags.settle_deg;
  for (const std::string& name : PoseNames()) {
    absl::StatusOr<Eigen::VectorXd> fallen = NamedPose(model, ground, name);
    if (!fallen.ok()) continue;
    for (const double tolerance : {0.02, 0.05, 0.1}) {
      std::mt19937 rng(10);
      std::uniform_real_distribution<double> unit(-1.0, 1.0);
      int settled = 0, planned = 0, refused = 0;
      double worst_move = 0.0;
      for (int i = 0; i < flags.settle; ++i) {
        Eigen::VectorXd q = *fallen;
        q[1] += 0.01 * unit(rng);
        for (int d = robot::kBaseDofs; d < q.size(); ++d)
          q[d] += deg * std::numbers::pi / 180 * unit(rng);
        QueryParams query = BaseQuery(flags);
        query.settle_tolerance = tolerance;
        absl::StatusOr<RecoveryPlan> plan = planner.Plan(q, std::nullopt, standing, query);
        if (!plan.ok()) {
          ++refused;
          continue;
        }
        ++settled;
        worst_move = std::max(worst_move, plan->start_settle.max_move);
        planned += plan->feasible;
      }
      std::cout << name << " +-1 cm, +-" << deg << " deg, settle tolerance " << tolerance
                << " m: " << settled << " settle (largest move " << std::setprecision(3)
                << worst_move << " m), " << planned << " plan, " << refused << " refused\n";
    }
  }
}

// One named pose: the plans and frontiers the thesis reports.
void NamedPoseExperiments(const Flags& flags, const std::string& name,
                          const robot::RobotModel& model, const geometry::Surface& ground,
                          const RecoveryPlanner& planner, const StandingGoal& standing,
                          const Eigen::VectorXd& build) {
  absl::StatusOr<Eigen::VectorXd> start = NamedPose(model, ground, name);
  std::cout << name << ":\n";
  if (!start.ok()) {
    std::cout << "  no such pose on this ground: " << start.status().message() << "\n";
    return;
  }
  auto timed = [&](const Eigen::VectorXd& limits, const std::string& label) {
    QueryParams q = BaseQuery(flags);
    q.limits = limits;
    const auto t = std::chrono::steady_clock::now();
    absl::StatusOr<RecoveryPlan> plan = planner.Plan(*start, std::nullopt, standing, q);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    if (!plan.ok()) {
      std::cout << "  " << label << ": error " << plan.status() << "\n";
      return;
    }
    Print(label, model, *plan, ms);
    if (!flags.replay || !plan->feasible) return;
    absl::StatusOr<sim::ReplayReport> r =
        sim::Replay(model, ground, plan->waypoints, limits, standing);
    std::cout << "    MuJoCo: " << (r.ok() ? r->summary : std::string(r.status().message()))
              << "\n";
  };
  timed(build, "build limits (100 Nm)");
  const auto tf = std::chrono::steady_clock::now();
  absl::StatusOr<UniformFrontier> frontier =
      FindUniformFrontier(planner, build, *start, std::nullopt, standing, {});
  const double fms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tf).count();
  if (!frontier.ok() || !frontier->exists) {
    std::cout << "  no frontier: "
              << (frontier.ok() ? frontier->at.reason : std::string(frontier.status().message()))
              << "\n";
    return;
  }
  const Waypoint& worst = frontier->at.waypoints[frontier->bottleneck_waypoint];
  std::cout << "  frontier " << std::setprecision(4) << frontier->limits[0] << " Nm ("
            << frontier->probes << " queries, " << std::setprecision(3) << fms
            << " ms); bottleneck: " << model.joints()[frontier->bottleneck_joint].name << " at "
            << std::setprecision(3) << frontier->bottleneck_ratio << " of its limit holding the "
            << frontier->at.stability_margin << " m margin ("
            << std::abs(worst.torque[frontier->bottleneck_joint]) << " Nm undisplaced) in ["
            << StateName(worst.state, model.contact_names()) << "], waypoint "
            << frontier->bottleneck_waypoint << " of " << frontier->at.waypoints.size() << "\n";
  for (const LimitCase& c : LimitsAroundTheFrontier(planner, *start, standing, BaseQuery(flags),
                                                    build, frontier->limits)) {
    timed(c.limits, c.label);
  }
  timed(frontier->limits * 0.9, "90% of the frontier");
}

}  // namespace

int main(int argc, char** argv) {
  Flags flags;
  CLI::App app("The thesis's recovery experiments (4.4) on one recovery map per ground.",
               "recovery_experiments");
  tools::AddInputFlags(app, flags.inputs);
  app.add_option("--step", flags.step, "lattice step of the map (m)")->capture_default_str();
  app.add_option("--coarsest-step", flags.coarsest_step,
                 "an adaptive lattice: spacing widens to this (m) where the ground is straight");
  app.add_option("--per-sample", flags.per_sample, "postures kept per sample")
      ->capture_default_str();
  app.add_option("--margin", flags.margin, "the map's stability margin (m)")->capture_default_str();
  app.add_option("--cache", flags.cache, "load the map from FILE if there, else build and save it");
  app.add_option("--tilt-deg", flags.tilt_deg, "standing goal's upright tolerance (degrees)");
  app.add_option("--steer-candidates", flags.steer_candidates, "map vertices steering tries")
      ->capture_default_str();
  app.add_option("--perturbed", flags.perturbed, "success rate over N perturbed starts");
  app.add_option("--pose", flags.pose, "the named pose those starts are perturbed from")
      ->capture_default_str();
  app.add_flag("--grow", flags.grow, "then plan them again growing the map (thesis 6.1)");
  app.add_option("--cut", flags.cut,
                 "then grow each start on the map without its vertices within R m (map_cut.h)")
      ->check(CLI::PositiveNumber);
  app.add_option("--grow-rings", flags.growth.rings,
                 "contact states growth solves: 1, the start's; 2, also those next to it")
      ->check(CLI::Range(1, 2))
      ->capture_default_str();
  app.add_option("--grow-samples", flags.growth.max_samples,
                 "lattice samples growth solves per contact state")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--grow-links", flags.growth.links, "map vertices each new vertex is joined to")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--skip-named", flags.skip_named, "skip the named poses' experiments");
  app.add_flag("--replay", flags.replay, "replay the named poses' plans in MuJoCo (sim/replay.h)");
  app.add_option("--amplitude", flags.amplitude, "joint perturbation of those starts (rad)")
      ->capture_default_str();
  app.add_option("--at", flags.at, "where prone starts lie: a fraction of the ground's length")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_flag("--verbose", flags.verbose, "say why each perturbed start is not steerable");
  app.add_option("--settle", flags.settle, "N estimator-like starts per fallen pose");
  app.add_option("--settle-deg", flags.settle_deg, "joint noise of those starts (degrees)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const robot::RobotModel model = tools::OrExit(tools::LoadRobot(flags.inputs), "robot");
  const geometry::Surface ground = tools::OrExit(tools::LoadGround(flags.inputs), "ground");
  const Roadmap map = BuildOrLoad(flags, model, ground);
  const RecoveryPlanner planner(map, model, ground);
  StandingGoal standing = tools::OrExit(StandingFor(model), "standing goal");
  if (flags.tilt_deg >= 0) standing.upright_tolerance = flags.tilt_deg * std::numbers::pi / 180;
  const Eigen::VectorXd build = map.info().build_limits;
  if (flags.perturbed > 0) SuccessRate(flags, model, ground, planner, standing, build);
  if (flags.perturbed > 0 && flags.grow) GrowingStarts(flags, model, ground, map);
  if (flags.perturbed > 0 && flags.cut > 0) CutStarts(flags, model, ground, map);
  if (flags.settle > 0) EstimatorStarts(flags, model, ground, planner, standing);
  if (flags.skip_named) return 0;
  for (const std::string& name : PoseNames()) {
    NamedPoseExperiments(flags, name, model, ground, planner, standing, build);
  }
  return 0;
}
