// The MuJoCo replay (sim/), the number issue 10 asks for: CPU seconds per simulated second
// (target: a 10 s replay in under 2 s of CPU).
//  * BM_Compile/<ground>: MJCF text and MuJoCo's compile, flat (a plane) and curved (120 boxes);
//  * BM_HoldStanding: skeleton5 balanced on its feet, held for 10 s;
//  * BM_HoldCurledOnCurved: lying curled in a valley of the curved ground (boxes), 10 s;
//  * BM_ReplayProne: the prone plan at 100 Nm on a step-0.4 flat map, played to its end and
//    through the hold (not stopped at the fall), so every simulated second is counted.
// The smoke run in CI leaves out BM_ReplayProne (it builds a map first).
#include <benchmark/benchmark.h>

#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "core/geometry/surface_json.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/internal/builder.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/query.h"
#include "core/robot/skeleton5.h"
#include "sim/mjcf.h"
#include "sim/mujoco_model.h"
#include "sim/replay.h"

namespace foothold::sim {
namespace {

const robot::RobotModel& Model() {
  static const robot::RobotModel model = *robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR);
  return model;
}

geometry::Surface Ground(const std::string& name) {
  std::ifstream f(std::string(FOOTHOLD_DEPLOY_DIR) + "/surfaces/" + name + ".json");
  std::stringstream ss;
  ss << f.rdbuf();
  return *geometry::ParseSurfaceJson(ss.str());
}

const geometry::Surface& Flat() {
  static const geometry::Surface flat = Ground("flat");
  return flat;
}

void Count(benchmark::State& state, const ReplayReport& r) {
  state.counters["sim_s"] = r.simulated_seconds;
  state.counters["cpu_s"] = r.cpu_seconds;
  state.counters["cpu_per_sim_s"] = r.cpu_seconds / r.simulated_seconds;
  state.counters["step_us"] = 1e6 * r.timestep;
}

void BM_Compile(benchmark::State& state) {
  const geometry::Surface ground = state.range(0) == 0 ? Flat() : Ground("curved");
  for (auto _ : state) {
    absl::StatusOr<std::string> xml = MjcfFor(Model(), ground);
    absl::StatusOr<MujocoModel> sim = MujocoModel::FromMjcf(*xml);
    if (!sim.ok()) state.SkipWithError(std::string(sim.status().message()).c_str());
    benchmark::DoNotOptimize(sim);
  }
}
BENCHMARK(BM_Compile)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_HoldStanding(benchmark::State& state) {
  pim::Waypoint w;
  w.q = Eigen::VectorXd::Zero(Model().num_dofs());
  w.q[4] = -6.5 * std::numbers::pi / 180.0;  // torso forward, arms forward: mid-foot
  w.q[5] = 0.5 * std::numbers::pi;
  w.state = pim::StandingFor(Model())->feet;
  w.torque = kinematics::Kinematics(Model(), w.q).GravityVector().tail(Model().num_joints());
  w.contacts = pim::ActiveContacts(w.state);
  w.forces.assign(w.contacts.size(), Eigen::Vector2d::Zero());
  ReplayOptions options;
  options.schedule.settle = 0.0;
  options.schedule.hold = 10.0;
  ReplayReport last;
  for (auto _ : state) {
    absl::StatusOr<ReplayReport> r =
        Replay(Model(), Flat(), {w}, Model().torque_limits(), *pim::StandingFor(Model()), options);
    if (!r.ok() || !r->stays_standing) state.SkipWithError("the balanced pose did not stand");
    if (r.ok()) last = *std::move(r);
  }
  Count(state, last);
}
BENCHMARK(BM_HoldStanding)->Unit(benchmark::kMillisecond);

// Lying curled in a valley of the curved ground (120 boxes), held 10 s.
void BM_HoldCurledOnCurved(benchmark::State& state) {
  const geometry::Surface curved = Ground("curved");
  const Eigen::VectorXd q = *pim::NamedPose(Model(), curved, "curled");
  const pim::PoseChecker poses(Model(), curved, Model().torque_limits());
  pim::Waypoint w;
  w.q = q;
  w.state = poses.Touching(q);
  const statics::EquilibriumResult eq =
      poses.Solve(q, w.state, Model().torque_limits()).equilibrium;
  w.torque = eq.torque;
  w.contacts = pim::ActiveContacts(w.state);
  w.forces = eq.forces;
  ReplayOptions options;
  options.schedule.settle = 0.0;
  options.schedule.hold = 10.0;
  ReplayReport last;
  for (auto _ : state) {
    absl::StatusOr<ReplayReport> r =
        Replay(Model(), curved, {w}, Model().torque_limits(), *pim::StandingFor(Model()), options);
    if (!r.ok() || r->aborted) state.SkipWithError("the curled pose did not rest");
    if (r.ok()) last = *std::move(r);
  }
  Count(state, last);
}
BENCHMARK(BM_HoldCurledOnCurved)->Unit(benchmark::kMillisecond);

void BM_ReplayProne(benchmark::State& state) {
  static const pim::Roadmap map = [] {
    pim::RecoveryBuildParams params;
    params.sampling.step = 0.4;
    params.threads = 2;
    return *pim::BuildRoadmap(Model(), Flat(), params);
  }();
  pim::QueryParams query;
  query.limits = Model().torque_limits();
  const absl::StatusOr<pim::RecoveryPlan> plan =
      pim::RecoveryPlanner(map, Model(), Flat())
          .Plan(*pim::NamedPose(Model(), Flat(), "prone"), std::nullopt, *pim::StandingFor(Model()),
                query);
  if (!plan.ok() || !plan->feasible) {
    state.SkipWithError("no prone plan");
    return;
  }
  ReplayOptions options;
  options.abort_com_height_deviation = std::numeric_limits<double>::infinity();
  ReplayReport last;
  for (auto _ : state) {
    absl::StatusOr<ReplayReport> r =
        Replay(Model(), Flat(), plan->waypoints, query.limits, *pim::StandingFor(Model()), options);
    if (!r.ok()) state.SkipWithError(std::string(r.status().message()).c_str());
    if (r.ok()) last = *std::move(r);
  }
  Count(state, last);
}
BENCHMARK(BM_ReplayProne)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace foothold::sim
