// How complete are torque-limit masks? (issue 5): for each of several limit vectors, plan from
// many fallen poses on (a) the map built at the robot's limits and masked with the limits, and
// (b) a map rebuilt with those limits as its build limits. A masked miss is a start that (b)
// plans and (a) does not; a masked gain is the reverse.
//   recovery_mask_completeness [--step 0.3] [--starts 40] (--help for all flags)
#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>

#include "core/pim/internal/builder.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/query.h"
#include "core/pim/internal/standing.h"
#include "tools/recovery/perturbed_starts.h"
#include "tools/recovery/tool_inputs.h"

using namespace foothold;
using namespace foothold::pim;

namespace {

// The limit vectors compared (knee, hip, shoulder, elbow in Nm).
std::vector<std::pair<std::string, Eigen::VectorXd>> LimitCases() {
  auto limits = [](double knee, double hip, double shoulder, double elbow) {
    Eigen::VectorXd l(4);
    l << knee, hip, shoulder, elbow;
    return l;
  };
  return {{"uniform 60", limits(60, 60, 60, 60)},
          {"uniform 40", limits(40, 40, 40, 40)},
          {"uniform 35", limits(35, 35, 35, 35)},
          {"elbow 25", limits(100, 100, 100, 25)},
          {"40, elbow 10", limits(40, 40, 40, 10)},
          {"hip 40", limits(100, 40, 100, 100)},
          {"knee 20", limits(20, 100, 100, 100)},
          {"shoulder 15", limits(100, 100, 15, 100)},
          // Near the full map's frontier (about 30.7 Nm at step 0.3), where a map built for the
          // lower limits could choose other postures and find plans the masked one cannot.
          {"uniform 32", limits(32, 32, 32, 32)},
          {"uniform 31", limits(31, 31, 31, 31)},
          {"uniform 30", limits(30, 30, 30, 30)},
          {"uniform 28", limits(28, 28, 28, 28)},
          {"hip 31", limits(100, 31, 100, 100)},
          {"32, elbow 4", limits(32, 32, 32, 4)}};
}

}  // namespace

int main(int argc, char** argv) {
  double step = 0.3;
  int count = 40;
  tools::ToolInputs inputs;
  CLI::App app("Masked maps against maps rebuilt at the limits, start by start.",
               "recovery_mask_completeness");
  tools::AddInputFlags(app, inputs);
  app.add_option("--step", step, "lattice step (m)")->capture_default_str();
  app.add_option("--starts", count, "perturbed prone starts (plus prone and curled)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const robot::RobotModel model = tools::OrExit(tools::LoadRobot(inputs), "robot");
  const geometry::Surface flat = tools::OrExit(tools::LoadGround(inputs), "ground");
  RecoveryBuildParams params;
  params.sampling.step = step;
  params.threads = 2;
  const Roadmap full = *BuildRoadmap(model, flat, params);
  const StandingGoal standing = *StandingFor(model);
  std::vector<Eigen::VectorXd> starts =
      PerturbedProneStarts(model, flat, *NamedPose(model, flat, "prone"), count, 7);
  starts.push_back(*NamedPose(model, flat, "prone"));
  starts.push_back(*NamedPose(model, flat, "curled"));
  const std::vector<std::pair<std::string, Eigen::VectorXd>> cases = LimitCases();
  std::cout << "step " << step << ", " << starts.size() << " starts, full map "
            << full.vertices().size() << " vertices\n";
  int total_miss = 0, total_gain = 0, total_rebuilt = 0;
  for (const auto& [label, l] : cases) {
    RecoveryBuildParams p = params;
    p.build_limits = l;
    const auto t0 = std::chrono::steady_clock::now();
    const Roadmap rebuilt = *BuildRoadmap(model, flat, p);
    const double build_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const RecoveryPlanner masked(full, model, flat), fresh(rebuilt, model, flat);
    QueryParams q;
    q.limits = l;
    int both = 0, miss = 0, gain = 0, neither = 0;
    double masked_ms = 0.0;
    for (const Eigen::VectorXd& s : starts) {
      const auto t1 = std::chrono::steady_clock::now();
      const bool a = masked.Plan(s, std::nullopt, standing, q)->feasible;
      masked_ms +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
      const bool b = fresh.Plan(s, std::nullopt, standing, q)->feasible;
      both += a && b;
      miss += !a && b;
      gain += a && !b;
      neither += !a && !b;
    }
    total_miss += miss;
    total_gain += gain;
    total_rebuilt += both + miss;
    std::cout << std::left << std::setw(14) << label << std::right << " both " << both
              << ", masked misses " << miss << ", masked only " << gain << ", neither " << neither
              << "; rebuild " << std::setprecision(3) << build_s << " s vs masked query "
              << masked_ms / starts.size() << " ms\n";
  }
  std::cout << "masked misses " << total_miss << " of the " << total_rebuilt
            << " plans the rebuilt maps found (" << std::setprecision(3)
            << 100.0 * total_miss / std::max(1, total_rebuilt) << "%); masked-only plans "
            << total_gain << "\n";
  return 0;
}
