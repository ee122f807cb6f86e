// The thesis's recovery experiments (4.4; issue 5), reproduced on one map per ground:
//   pim_experiments [ground] [lattice step] [per_sample]
// PIM_ROBOT=NAME runs another robot of deploy/robots (e.g. skeleton5-deep-knee);
// PIM_JOINT_RANGE="knee=0:178,..." (degrees) widens or narrows its joint ranges.
// For every named fallen pose: a plan at the build limits (100 Nm), the lowest uniform limit at
// which the map plans (the frontier) with the pose that needs it, that limit with the elbow at a
// quarter of it (from the same map, by masking), and the answer just below the frontier. Each
// line gives the contact-state sequence, the peak torque ratio per joint, the plan length and the
// query time. Not a test: the numbers go in the README; recovery_test.cc asserts the shape.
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

#include "core/pim/internal/builder.h"
#include "core/pim/internal/frontier.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/query.h"
#include "tests/pim/test_data.h"

using namespace foothold;
using namespace foothold::pim;

namespace {

std::vector<std::string> ContactNames(const robot::RobotModel& model) {
  std::vector<std::string> names;
  for (const auto& c : model.contacts()) names.push_back(c.name);
  return names;
}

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
  // The joint range the plan uses, to compare with the model's (see PIM_JOINT_RANGE).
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
        << StateName(plan.waypoints[*at].state, ContactNames(model)) << "]";
    return out.str();
  };
  std::cout << "\n    smallest margin " << tightest(false) << "; before standing "
            << tightest(true);
  std::cout << "\n    states:";
  for (ContactState s : plan.states) std::cout << " [" << StateName(s, ContactNames(model)) << "]";
  std::cout << "\n";
}

// PIM_STEER_CANDIDATES: how many map vertices steering tries (QueryParams::steer_candidates).
QueryParams BaseQuery() {
  QueryParams q;
  if (const char* n = std::getenv("PIM_STEER_CANDIDATES")) q.steer_candidates = std::atoi(n);
  return q;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string ground_name = argc > 1 ? argv[1] : "flat";
  const robot::RobotModel model = LoadRobotForTools();
  const geometry::Surface ground = LoadGround(ground_name);
  RecoveryBuildParams params;
  params.sampling.step = argc > 2 ? std::atof(argv[2]) : 0.2;
  if (argc > 3) params.select.per_sample = std::atoi(argv[3]);
  // PIM_MARGIN=M: the map's stability margin in metres (default statics::kDefaultMargin).
  if (const char* m = std::getenv("PIM_MARGIN")) params.stability_margin = std::atof(m);
  params.threads = 2;
  const auto t0 = std::chrono::steady_clock::now();
  // PIM_CACHE=FILE: load the map from FILE if it is there, else build it and save it there.
  const char* cache = std::getenv("PIM_CACHE");
  absl::StatusOr<Roadmap> map = absl::NotFoundError("no cache");
  if (cache) {
    std::ifstream in(cache, std::ios::binary);
    if (in) map = Roadmap::Deserialize(std::string(std::istreambuf_iterator<char>(in), {}));
  }
  if (!map.ok()) {
    map = BuildRoadmap(model, ground, params);
    if (map.ok() && cache) std::ofstream(cache, std::ios::binary) << map->Serialize();
  }
  if (!map.ok()) {
    std::cerr << map.status() << "\n";
    return 1;
  }
  std::cout << ground_name << ", step " << params.sampling.step << ", margin "
            << map->info().stability_margin << " m: " << map->vertices().size() << " vertices, "
            << map->edges().size() << " edges, built in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s\n";
  const RecoveryPlanner planner(*map, model, ground);
  StandingGoal standing = *StandingFor(model);
  if (const char* tilt = std::getenv("PIM_TILT_DEG"))
    standing.upright_tolerance = std::atof(tilt) * std::numbers::pi / 180;
  const Eigen::VectorXd build = map->info().build_limits;
  // PIM_PERTURBED=N: the success rate over N perturbed prone starts at the build limits.
  if (const char* n = std::getenv("PIM_PERTURBED")) {
    absl::StatusOr<Eigen::VectorXd> prone = NamedPose(model, ground, "prone");
    if (!prone.ok()) {
      std::cerr << prone.status() << "\n";
      return 1;
    }
    const std::vector<Eigen::VectorXd> starts =
        PerturbedProneStarts(model, ground, *prone, std::atoi(n), 2026);
    int planned = 0, not_steerable = 0;
    for (const Eigen::VectorXd& start : starts) {
      QueryParams q = BaseQuery();
      q.limits = build;
      const auto t = std::chrono::steady_clock::now();
      absl::StatusOr<RecoveryPlan> plan = planner.Plan(start, std::nullopt, standing, q);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
      if (plan.ok() && plan->feasible) ++planned;
      if (plan.ok() && plan->failure == Failure::kStart) {
        ++not_steerable;
        if (std::getenv("PIM_VERBOSE"))
          std::cout << "  not steerable in " << ms << " ms: " << plan->reason << "\n";
      }
    }
    std::cout << "perturbed prone starts: " << planned << " of " << starts.size() << " planned, "
              << not_steerable << " not steerable\n";
  }
  // PIM_SETTLE=N: N starts per fallen pose as a state estimator reports them (height off by up
  // to 1 cm, every joint by up to PIM_SETTLE_DEG degrees, default 3), at three settle tolerances.
  if (const char* n = std::getenv("PIM_SETTLE")) {
    const double deg =
        std::getenv("PIM_SETTLE_DEG") ? std::atof(std::getenv("PIM_SETTLE_DEG")) : 3.0;
    for (const std::string& name : PoseNames()) {
      absl::StatusOr<Eigen::VectorXd> fallen = NamedPose(model, ground, name);
      if (!fallen.ok()) continue;
      for (const double tolerance : {0.02, 0.05, 0.1}) {
        std::mt19937 rng(10);
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        int settled = 0, planned = 0, refused = 0;
        double worst_move = 0.0;
        for (int i = 0; i < std::atoi(n); ++i) {
          Eigen::VectorXd q = *fallen;
          q[1] += 0.01 * unit(rng);
          for (int d = robot::kBaseDofs; d < q.size(); ++d)
            q[d] += deg * std::numbers::pi / 180 * unit(rng);
          QueryParams query = BaseQuery();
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
  for (const std::string& name : PoseNames()) {
    absl::StatusOr<Eigen::VectorXd> start = NamedPose(model, ground, name);
    std::cout << name << ":\n";
    if (!start.ok()) {
      std::cout << "  no such pose on this ground: " << start.status().message() << "\n";
      continue;
    }
    auto timed = [&](const Eigen::VectorXd& limits, const std::string& label) {
      QueryParams q = BaseQuery();
      q.limits = limits;
      const auto t = std::chrono::steady_clock::now();
      absl::StatusOr<RecoveryPlan> plan = planner.Plan(*start, std::nullopt, standing, q);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
      if (!plan.ok())
        std::cout << "  " << label << ": error " << plan.status() << "\n";
      else
        Print(label, model, *plan, ms);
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
      continue;
    }
    const Waypoint& worst = frontier->at.waypoints[frontier->bottleneck_waypoint];
    std::cout << "  frontier " << std::setprecision(4) << frontier->limits[0] << " Nm ("
              << frontier->probes << " queries, " << std::setprecision(3) << fms
              << " ms); bottleneck: " << model.joints()[frontier->bottleneck_joint].name << " at "
              << std::setprecision(3) << frontier->bottleneck_ratio << " of its limit holding the "
              << frontier->at.stability_margin << " m margin ("
              << std::abs(worst.torque[frontier->bottleneck_joint]) << " Nm undisplaced) in ["
              << StateName(worst.state, ContactNames(model)) << "], waypoint "
              << frontier->bottleneck_waypoint << " of " << frontier->at.waypoints.size() << "\n";
    timed(frontier->limits, "at the frontier");
    Eigen::VectorXd weak = frontier->limits;
    weak[3] /= 4.0;
    timed(weak, "frontier, elbow at a quarter");
    // The weakest elbow the plan survives with the other joints at the frontier (bisection on
    // the full planner, 1 % of the frontier).
    auto plans = [&](const Eigen::VectorXd& limits) {
      QueryParams q = BaseQuery();
      q.limits = limits;
      absl::StatusOr<RecoveryPlan> p = planner.Plan(*start, std::nullopt, standing, q);
      return p.ok() && p->feasible;
    };
    // The weakest elbow that plans with the other joints at `others` (bisection, 1 %).
    auto weakest_elbow = [&](const Eigen::VectorXd& others) {
      double ok = others[3], fails = 0.0;
      while (ok - fails > 0.01 * others[3]) {
        Eigen::VectorXd probe = others;
        probe[3] = 0.5 * (ok + fails);
        (plans(probe) ? ok : fails) = probe[3];
      }
      return ok;
    };
    weak[3] = weakest_elbow(frontier->limits);
    timed(weak, "frontier, weakest elbow " + std::to_string(weak[3]).substr(0, 5) + " Nm");
    Eigen::VectorXd weak_at_build = build;
    weak_at_build[3] = weakest_elbow(build);
    timed(weak_at_build,
          "100 Nm, weakest elbow " + std::to_string(weak_at_build[3]).substr(0, 5) + " Nm");
    Eigen::VectorXd weak_elbow = build;
    weak_elbow[3] /= 4.0;
    timed(weak_elbow, "100 Nm, elbow at 25 Nm");
    timed(frontier->limits * 0.9, "90% of the frontier");
  }
  return 0;
}
